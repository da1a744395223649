//! The CSV writers of sweeps and maps: exact headers, one line per point or
//! cell in order, numbers that read back to the written f64, and values
//! checked against closed forms.
//!
//! Moved from `crates/beatlab-cli/src/export/csv_tests.rs` (issue 27: the CLI compiles once).

#[path = "../../../beatlab-tests/tests/common/mod.rs"]
mod common;
use beatlab::facade::Model;
use beatlab::facade::{BeatMap, FrequencyUnit, MapChunk, MapData, ParamRange, Quantity, Spacing};
use beatlab_cli::__internals::export::map::map_column;
use beatlab_cli::__internals::export::{
    write_map_csv, write_sweep_csv, MapCsv, RowBlocks, SweepCsv, BLOCK_ROWS,
};
use common::*;
use std::f64::consts::PI;

/// The sweep of `range` over `model` by the facade (the dense solver).
fn sweep_of(
    model: &beatlab::facade::Model,
    range: &beatlab::facade::ParamRange,
) -> beatlab::Result<beatlab::facade::SweepResult> {
    beatlab::Study::new(model.clone()).sweep(range, &Default::default())
}

/// Reads a CSV number as written (`inf` for +∞).
fn number(s: &str) -> f64 {
    s.parse::<f64>()
        .unwrap_or_else(|e| panic!("{s:?} is not a number: {e}"))
}

fn pendulums() -> Model {
    Model::from_path(&model_path("pendulums.toml")).unwrap()
}

#[test]
fn sweep_csv_has_one_exact_line_per_value() {
    let model = pendulums();
    let range = ParamRange::parse("k=0:30:4", Spacing::Linear, &model).unwrap();
    let sweep = sweep_of(&model, &range).unwrap();
    let mut out = Vec::new();
    write_sweep_csv(&mut out, &sweep, None).unwrap();
    let text = String::from_utf8(out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "k,omega1_rad_s,omega2_rad_s,frequency1_hz,frequency2_hz,beat_period_s,degenerate"
    );
    assert_eq!(lines.len(), 1 + 4);
    assert!(text.ends_with('\n'));
    for (i, (line, point)) in lines[1..].iter().zip(&sweep.points).enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 7, "line {i}: {line}");
        let k = 10.0 * i as f64;
        assert_eq!(number(f[0]), k);
        // Shortest round-trip numbers: what is read back is what was written.
        assert_eq!(number(f[1]), point.modes[0].omega_rad_s);
        let w = pendulum_omegas(&model, k);
        for j in 0..2 {
            assert_rel(number(f[1 + j]), w[j], 1e-12, "ω in the CSV");
            assert_rel(number(f[3 + j]), w[j] / (2.0 * PI), 1e-12, "f in the CSV");
        }
        if k == 0.0 {
            // Uncoupled identical pendulums: ω1 = ω2, no beat.
            assert_eq!((f[5], f[6]), ("inf", "true"), "line {i}: {line}");
        } else {
            assert_rel(number(f[5]), 2.0 * PI / (w[1] - w[0]), 1e-11, "T_b");
            assert_eq!(f[6], "false");
        }
    }
}

#[test]
fn map_csv_lists_every_cell_row_by_row() {
    let model = Model::load("paper").unwrap();
    // (c1, c2) = (500, 750) N/m is the paper system's K ∝ M point: T_b = ∞.
    let x = ParamRange::parse("c1=250:750:3", Spacing::Linear, &model).unwrap();
    let y = ParamRange::parse("c2=250:1000:4", Spacing::Linear, &model).unwrap();
    let map = BeatMap::new(&model, x, y, Quantity::BeatPeriod).unwrap();
    let data = MapData::compute(&map).unwrap();
    assert_eq!(data.values.len(), 12);
    let mut whole = Vec::new();
    write_map_csv(&mut whole, &data.summary, &data.values).unwrap();
    let text = String::from_utf8(whole.clone()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "c1,c2,beat_period_s");
    assert_eq!(lines.len(), 1 + 12);
    let mut infinite = 0;
    for (n, line) in lines[1..].iter().enumerate() {
        let (i, j) = (n / 3, n % 3);
        let (c1, c2) = (250.0 + 250.0 * j as f64, 250.0 + 250.0 * i as f64);
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!((number(f[0]), number(f[1])), (c1, c2), "line {n}: {line}");
        assert_eq!(number(f[2]), data.values[n], "line {n}: read back");
        if (c1, c2) == (500.0, 750.0) {
            assert_eq!(f[2], "inf", "the K ∝ M cell");
            infinite += 1;
        } else {
            let mut m = model.clone();
            m.set_parameter("c1", c1).unwrap();
            m.set_parameter("c2", c2).unwrap();
            let s = m.assemble().unwrap();
            let want = eq11_beat_period(&s.mass_matrix, &s.stiffness_matrix);
            assert_rel(number(f[2]), want, 1e-9, line);
        }
    }
    assert_eq!(infinite, 1);
    // Written chunk by chunk (as `beatlab map` streams it): the same bytes.
    let (xr, yr) = map.ranges();
    let csv = MapCsv::new(
        xr.parameter(),
        yr.parameter(),
        (map.quantity(), None),
        map.xs(),
        map.ys(),
    );
    let mut streamed = Vec::new();
    csv.write_header(&mut streamed).unwrap();
    for rows in [0..1, 1..3, 3..4] {
        let chunk = MapChunk {
            values: &data.values[rows.start * 3..rows.end * 3],
            rows,
            nx: 3,
        };
        csv.write_chunk(&mut streamed, &chunk).unwrap();
    }
    assert_eq!(streamed, whole);
}

#[test]
fn map_columns_name_quantity_and_unit() {
    let cases = [
        (Quantity::BeatPeriod, "beat_period_s"),
        (Quantity::Omega1, "omega1_rad_s"),
        (Quantity::Omega2, "omega2_rad_s"),
        (Quantity::Separation, "separation_rad_s"),
        (Quantity::Frequency1, "frequency1_hz"),
        (Quantity::Frequency2, "frequency2_hz"),
        (Quantity::BeatFrequency, "beat_frequency_hz"),
        (Quantity::Zeta1, "zeta1"),
        (Quantity::Zeta2, "zeta2"),
        (Quantity::DampedBeatPeriod, "damped_beat_period_s"),
    ];
    for (q, name) in cases {
        assert_eq!(map_column(q, None), name);
    }
    // Asked in another unit, the column says it.
    let rpm = Some(FrequencyUnit::Rpm);
    assert_eq!(map_column(Quantity::Omega1, rpm), "omega1_rpm");
    assert_eq!(map_column(Quantity::Frequency2, rpm), "frequency2_rpm");
    let hz = Some(FrequencyUnit::Hz);
    assert_eq!(map_column(Quantity::Separation, hz), "separation_hz");
    let rad = Some(FrequencyUnit::RadPerS);
    assert_eq!(
        map_column(Quantity::BeatFrequency, rad),
        "beat_frequency_rad_s"
    );
}

#[test]
fn damped_sweep_csv_keeps_its_columns_when_a_pair_splits() {
    // The quarter car's body mode becomes overdamped as cs grows (see
    // crates/beatlab-tests/tests/damped_studies.rs): some points have two damped
    // pairs, some one pair and two real poles.
    let qc = Model::from_path(&model_path("quarter-car.toml")).unwrap();
    let range = ParamRange::parse("cs=500:20000:40", Spacing::Log, &qc).unwrap();
    let sweep = beatlab::Study::new(qc.clone())
        .sweep(&range, &Default::default())
        .unwrap();
    // The CSV has the same columns whatever the point: ζ1, ζ2, f_d1, f_d2, real_poles.
    let mut csv = Vec::new();
    write_sweep_csv(&mut csv, &sweep, None).unwrap();
    let csv = String::from_utf8(csv).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        &head[7..],
        [
            "zeta1",
            "zeta2",
            "damped_frequency1_hz",
            "damped_frequency2_hz",
            "damped_beat_period_s",
            "real_poles"
        ]
    );
    let mut rows = 0;
    let mut with_real_poles = 0;
    for (line, p) in lines.zip(&sweep.points) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), head.len());
        let reals = p.damped.as_ref().unwrap().real_poles_per_s.len();
        assert_eq!(cells[12], reals.to_string());
        rows += 1;
        with_real_poles += usize::from(reals > 0);
    }
    // One line per point, and both kinds of point among them.
    assert_eq!(rows, sweep.points.len());
    assert!(
        with_real_poles > 0 && with_real_poles < rows,
        "{with_real_poles} of {rows}"
    );
}

/// The CSV of a streamed sweep written in chunks of `chunk` points, each
/// formatted into the same reused [`RowBlocks`] (as `beatlab sweep` does).
fn streamed_csv(model: &Model, range: &ParamRange, chunk: usize) -> String {
    let study = beatlab::Study::new(model.clone());
    let plan = study.sweep_plan(range, &Default::default()).unwrap();
    let csv = SweepCsv::new(range.parameter(), plan.modes(), plan.damped(), None);
    let mut out = Vec::new();
    csv.write_header(&mut out).unwrap();
    let mut blocks = RowBlocks::default();
    plan.run(chunk, |c| -> anyhow::Result<()> {
        csv.format_chunk(&c, &mut blocks);
        blocks.write_to(&mut out)?;
        Ok(())
    })
    .unwrap();
    String::from_utf8(out).unwrap()
}

#[test]
fn a_streamed_sweep_csv_is_the_whole_ones() {
    // Damped models: the same analyses per point, so the same bytes,
    // whatever the chunks (including blocks of the parallel formatter).
    let qc = Model::from_path(&model_path("quarter-car.toml")).unwrap();
    let range = ParamRange::parse("cs=500:20000:40", Spacing::Log, &qc).unwrap();
    let mut whole = Vec::new();
    write_sweep_csv(&mut whole, &sweep_of(&qc, &range).unwrap(), None).unwrap();
    let whole = String::from_utf8(whole).unwrap();
    for chunk in [1, 3, 40, 1000] {
        assert_eq!(streamed_csv(&qc, &range, chunk), whole, "chunks of {chunk}");
    }
    // Undamped: the map engine's kernels, so the numbers agree with the
    // dense modal solver's to a few ulps (bounded in the library's tests),
    // and chunks change no byte.
    let model = Model::load("paper").unwrap();
    let range = ParamRange::parse("c3=100:20000:5000", Spacing::Linear, &model).unwrap();
    let mut dense = Vec::new();
    write_sweep_csv(&mut dense, &sweep_of(&model, &range).unwrap(), None).unwrap();
    let dense = String::from_utf8(dense).unwrap();
    let one = streamed_csv(&model, &range, 1 << 20);
    assert_eq!(streamed_csv(&model, &range, 7), one);
    assert_eq!(streamed_csv(&model, &range, BLOCK_ROWS + 1), one);
    assert_eq!(one.lines().count(), dense.lines().count());
    assert_eq!(one.lines().next(), dense.lines().next());
    for (a, b) in one.lines().zip(dense.lines()).skip(1) {
        for (x, y) in a.split(',').zip(b.split(',')) {
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(x), Ok(y)) => assert!(x == y || (x - y).abs() <= 1e-13 * x.abs()),
                _ => assert_eq!(x, y),
            }
        }
    }
}
