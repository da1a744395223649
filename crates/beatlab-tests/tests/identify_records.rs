//! The record readers of `identify` (issue 30): `Measurement::load` on
//! crafted files — each format read to the numbers written (converted by
//! the units in the header), and each check triggered by a bad file, its
//! message naming the file, the line (or sample) and column and what is
//! allowed.

use beatlab::facade::{ClipCheck, FrfKind, Measurement, NpyWriter, ReadOptions};
use std::path::{Path, PathBuf};

/// Writes `bytes` to `name` in a fresh folder (kept alive by the guard).
fn file(name: &str, bytes: &[u8]) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, bytes).unwrap();
    (dir, path)
}

fn load(path: &Path, options: &ReadOptions) -> beatlab::Result<Measurement> {
    Measurement::load(path, options)
}

/// The message of loading `text` as `name` with `options`, the folder
/// replaced by `DIR`.
fn refusal(name: &str, text: &[u8], options: &ReadOptions) -> String {
    let (dir, path) = file(name, text);
    let e = load(&path, options).expect_err("a bad file must be refused");
    e.to_string()
        .replace(&dir.path().display().to_string(), "DIR")
}

fn time(m: Measurement) -> beatlab::facade::TimeRecord {
    match m {
        Measurement::Time(r) => r,
        Measurement::Frf(_) => panic!("expected a time record"),
    }
}

fn frf(m: Measurement) -> beatlab::facade::FrfRecord {
    match m {
        Measurement::Frf(r) => r,
        Measurement::Time(_) => panic!("expected FRFs"),
    }
}

#[test]
fn a_csv_with_times_and_units_reads_into_si() {
    // t in ms at 0.5 ms: 2000 Hz; x1 in mm, a1 in m/s², v in cm/s.
    let text = "# a comment line\nt [ms],x1 [mm],a1 [m/s^2],\"v [cm/s]\"\n0,1,2,3\n0.5,-4,5,6\n\n1.0,7,8,-9\n";
    let (_d, path) = file("r.csv", text.as_bytes());
    let r = time(load(&path, &ReadOptions::default()).unwrap());
    assert_eq!(r.channels, ["x1", "a1", "v"]);
    assert!(
        (r.rate_hz - 2000.0).abs() <= 1e-12 * 2000.0,
        "{}",
        r.rate_hz
    );
    let want = [
        1e-3, 2.0, 3e-2, // row 1
        -4e-3, 5.0, 6e-2, // row 2
        7e-3, 8.0, -9e-2,
    ];
    assert_eq!(r.samples(), 3);
    for (got, want) in r.data.iter().zip(want) {
        assert!((got - want).abs() <= 1e-15 * want.abs(), "{got} vs {want}");
    }
    assert_eq!(r.channel(1), [2.0, 5.0, 8.0]);
}

#[test]
fn a_csv_without_times_takes_the_rate_and_the_unit_option() {
    let text = "x1,x2 [m]\n1,2\n3,4\n5,6\n";
    let options = ReadOptions {
        rate_hz: Some(50.0),
        units: Some("mm".into()),
        ..ReadOptions::default()
    };
    let (_d, path) = file("r.csv", text.as_bytes());
    let r = time(load(&path, &options).unwrap());
    assert_eq!(r.rate_hz, 50.0);
    // x1 has no unit: the option's (mm); x2's header says m.
    assert_eq!(r.data, [1e-3, 2.0, 3e-3, 4.0, 5e-3, 6.0]);
    let m = refusal("r.csv", text.as_bytes(), &ReadOptions::default());
    assert_eq!(
        m,
        "DIR/r.csv: rate_hz = none: a CSV without a time column (t, time, t_s, t [ms], …) has no times: give its sampling rate (Hz)"
    );
}

#[test]
fn a_rate_given_with_times_must_agree_with_them() {
    let text = "t,x\n0,1\n0.01,2\n0.02,3\n";
    let agree = ReadOptions {
        rate_hz: Some(100.0),
        ..ReadOptions::default()
    };
    let (_d, path) = file("r.csv", text.as_bytes());
    assert_eq!(time(load(&path, &agree).unwrap()).rate_hz, 100.0);
    let m = refusal(
        "r.csv",
        text.as_bytes(),
        &ReadOptions {
            rate_hz: Some(110.0),
            ..ReadOptions::default()
        },
    );
    assert!(
        m.starts_with(
            "DIR/r.csv: line 3, column 1: t = 0.01 s, but a uniform record has t = 0.00909090909"
        ),
        "{m}"
    );
    assert!(
        m.contains("s there (from the given rate): 0.100 sample periods off"),
        "{m}"
    );
}

#[test]
fn non_uniform_times_are_refused_at_the_first_sample_off_the_grid() {
    // Δt = 0.25 from the ends; t = 0.505 is 0.02 periods off (> 0.01).
    let text = "x,t\n1,0\n2,0.25\n-1,0.505\n3,0.75\n";
    let m = refusal("r.csv", text.as_bytes(), &ReadOptions::default());
    assert_eq!(m, "DIR/r.csv: line 4, column 2: t = 0.505 s, but a uniform record has t = 0.5 s there (from the first and last t): 0.020 sample periods off, allowed at most 0.01 of a period");
    // Within the tolerance (0.004 periods): read.
    let (_d, path) = file("ok.csv", b"x,t\n1,0\n2,0.25\n-1,0.501\n3,0.75\n");
    assert!(load(&path, &ReadOptions::default()).is_ok());
    // A repeated time is a whole period off.
    let m = refusal("r.csv", b"t,x\n0,1\n0,2\n0.1,3\n", &ReadOptions::default());
    assert!(m.contains("line 3, column 1: t = 0 s"), "{m}");
}

/// A version 1.0 `.npy` of header dict `dict` and little-endian `values`.
fn npy_bytes(dict: &str, values: &[f64]) -> Vec<u8> {
    let mut f = b"\x93NUMPY\x01\x00".to_vec();
    f.extend_from_slice(&(dict.len() as u16 + 1).to_le_bytes());
    f.extend_from_slice(dict.as_bytes());
    f.push(b'\n');
    for v in values {
        f.extend_from_slice(&v.to_le_bytes());
    }
    f
}

#[test]
fn npy_records_read_in_c_and_fortran_order() {
    let data = [1.0, -2.0, 3.5, 4.0, 0.25, -6.0];
    let mut bytes = Vec::new();
    let mut w = NpyWriter::new(&mut bytes, &[3, 2]).unwrap();
    w.write(&data).unwrap();
    w.finish().unwrap();
    let options = ReadOptions {
        rate_hz: Some(10.0),
        ..ReadOptions::default()
    };
    let (_d, path) = file("r.npy", &bytes);
    let r = time(load(&path, &options).unwrap());
    assert_eq!(r.channels, ["ch1", "ch2"]);
    assert_eq!((r.rate_hz, r.samples()), (10.0, 3));
    assert_eq!(r.data, data);
    // The same array in Fortran order: the columns one after the other.
    let dict = "{'descr': '<f8', 'fortran_order': True, 'shape': (3, 2), }";
    let f = npy_bytes(dict, &[1.0, 3.5, 0.25, -2.0, 4.0, -6.0]);
    let (_e, path) = file("f.npy", &f);
    assert_eq!(time(load(&path, &options).unwrap()).data, data);
    // Without a rate: refused, saying so.
    let (_g, path) = file("r.npy", &bytes);
    let e = load(&path, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.ends_with(
            "r.npy: rate_hz = none: a .npy array has no times: give its sampling rate (Hz)"
        ),
        "{e}"
    );
    // Another dtype: named with its offset.
    let bad = npy_bytes(&dict.replace("<f8", "<i8"), &[0.0; 6]);
    let (_h, path) = file("i.npy", &bad);
    let e = load(&path, &options).unwrap_err().to_string();
    assert!(
        e.ends_with("i.npy: byte 20: dtype <i8; allowed: float64 (<f8, >f8)"),
        "{e}"
    );
}

#[test]
fn nan_and_infinity_are_named_by_line_and_column_or_sample_and_channel() {
    let m = refusal(
        "r.csv",
        b"t,x1,x2\n0,1,2\n1,nan,3\n",
        &ReadOptions::default(),
    );
    assert!(
        m.starts_with(
            "DIR/r.csv: line 3, column 2: nan is not finite; every sample must be a finite number"
        ),
        "{m}"
    );
    let mut bytes = Vec::new();
    let mut w = NpyWriter::new(&mut bytes, &[2, 2]).unwrap();
    w.write(&[1.0, 2.0, 3.0, f64::INFINITY]).unwrap();
    w.finish().unwrap();
    let options = ReadOptions {
        rate_hz: Some(1.0),
        ..ReadOptions::default()
    };
    let m = refusal("r.npy", &bytes, &options);
    assert!(
        m.starts_with("DIR/r.npy: sample 2, channel 2: inf is not finite"),
        "{m}"
    );
    let e = Measurement::from_samples(
        "the array",
        vec![0.0, 1.0, f64::NAN, 2.0],
        vec!["a".into(), "b".into()],
        10.0,
        ClipCheck::Refuse,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("the array: sample 2, channel 1: NaN is not finite"),
        "{e}"
    );
}

#[test]
fn clipped_channels_are_refused_at_the_start_of_the_run() {
    // x2 holds its largest value 5 for 3 samples (lines 4–6): clipped.
    let text = "t,x1,x2\n0,1,0\n1,2,3\n2,-1,5\n3,3,5\n4,0,5\n5,1,-2\n";
    let m = refusal("r.csv", text.as_bytes(), &ReadOptions::default());
    assert_eq!(m, "DIR/r.csv: line 4, column 3: channel \"x2\" stays at its largest value 5 for 3 consecutive samples; a run of 3 or more samples at a channel's extreme is taken as clipping (saturated sensor or range): re-record with a larger range, or cut the record");
    // Two samples at the extreme are not a run of 3; nor are 3 equal values below it.
    let ok = "t,x1,x2\n0,1,0\n1,2,3\n2,-1,5\n3,3,5\n4,0,4\n5,1,4\n6,1,4\n";
    let (_d, path) = file("ok.csv", ok.as_bytes());
    assert!(load(&path, &ReadOptions::default()).is_ok());
    // The smallest value too; allowed on request.
    let low = "t,x\n0,1\n1,-2\n2,-2\n3,-2\n4,0.5\n";
    let m = refusal("r.csv", low.as_bytes(), &ReadOptions::default());
    assert!(m.starts_with("DIR/r.csv: line 3, column 2: channel \"x\" stays at its smallest value -2 for 3 consecutive samples"), "{m}");
    let (_e, path) = file("low.csv", low.as_bytes());
    let allow = ReadOptions {
        clipping: ClipCheck::Allow,
        ..ReadOptions::default()
    };
    assert_eq!(time(load(&path, &allow).unwrap()).samples(), 5);
    // A channel at rest (all zeros) is not clipped.
    let (_f, path) = file("zero.csv", b"t,x\n0,0\n1,0\n2,0\n3,0\n");
    assert!(load(&path, &ReadOptions::default()).is_ok());
}

#[test]
fn malformed_tables_are_named() {
    let d = ReadOptions::default();
    assert_eq!(
        refusal("e.csv", b"", &d),
        "DIR/e.csv: no header line (the file is empty or holds only comments)"
    );
    assert_eq!(
        refusal("e.csv", b"# only\n\n", &d),
        "DIR/e.csv: no header line (the file is empty or holds only comments)"
    );
    assert_eq!(
        refusal("e.csv", b"t,x\n", &d),
        "DIR/e.csv: no data row after the header"
    );
    assert_eq!(
        refusal("e.csv", b"# c\nt,x\n0,1\n1,2,3\n", &d),
        "DIR/e.csv: line 4: 3 cells, but the header (line 2) has 2 columns; every row must have one cell per column"
    );
    assert_eq!(
        refusal("e.csv", b"t,x\n0,1\n1\n", &d),
        "DIR/e.csv: line 3: 1 cells, but the header (line 1) has 2 columns; every row must have one cell per column"
    );
    assert_eq!(
        refusal("e.csv", b"t,x\n0,1\n1,1e\n", &d),
        "DIR/e.csv: line 3, column 2: \"1e\" is not a number"
    );
    assert_eq!(
        refusal("e.csv", b"t,x [mm],y,x [m]\n0,1,2,3\n", &d),
        "DIR/e.csv: line 1, column 4: the column \"x\" is also column 2; each column name must be unique"
    );
    assert_eq!(
        refusal("e.csv", b"t\n0\n1\n", &d),
        "DIR/e.csv: line 1, column 2: the header \"t\" has no channel; allowed: a time column `t` (optional) and one column per channel"
    );
}

#[test]
fn units_must_be_of_a_channel_or_of_time() {
    let d = ReadOptions::default();
    let m = refusal("u.csv", b"t,x1 [N]\n0,1\n1,2\n", &d);
    assert!(m.starts_with("DIR/u.csv: column 2 (\"x1 [N]\"): [N] is a force (N); allowed: a unit of length, velocity or acceleration"), "{m}");
    let m = refusal("u.csv", b"t [mm],x1\n0,1\n1,2\n", &d);
    assert!(
        m.starts_with(
            "DIR/u.csv: column 1 (\"t [mm]\"): [mm] is a length (m); allowed: a unit of time"
        ),
        "{m}"
    );
    let m = refusal("u.csv", b"t,x1 [furlong]\n0,1\n1,2\n", &d);
    assert!(
        m.starts_with("DIR/u.csv: column 2 (\"x1 [furlong]\"): "),
        "{m}"
    );
    assert!(m.contains("furlong"), "{m}");
}

#[test]
fn frf_csvs_read_re_im_or_magnitude_and_phase() {
    let text = "f_hz,x1_re,x1_im,x2_abs,x2_phase_deg\n0,1,0,2,180\n1.5,0.5,-0.25,4,90\n";
    let (_d, path) = file("h.csv", text.as_bytes());
    let r = frf(load(&path, &ReadOptions::default()).unwrap());
    assert_eq!(r.kind, FrfKind::Receptance);
    assert_eq!(r.outputs, ["x1", "x2"]);
    assert_eq!(r.frequencies_hz, [0.0, 1.5]);
    let want = [(1.0, 0.0), (-2.0, 0.0), (0.5, -0.25), (0.0, 4.0)];
    for (z, (re, im)) in r.values.iter().zip(want) {
        assert!(
            (z.re - re).abs() < 1e-15 && (z.im - im).abs() < 1e-15,
            "{z} vs {re}{im:+}i"
        );
    }
    // f_rpm is converted into Hz; the kind is taken from the options.
    let (_e, path) = file("h.csv", b"f_rpm,q_re,q_im\n60,1,2\n120,3,4\n");
    let options = ReadOptions {
        kind: Some(FrfKind::Accelerance),
        ..ReadOptions::default()
    };
    let r = frf(load(&path, &options).unwrap());
    assert_eq!(
        (r.frequencies_hz.as_slice(), r.kind),
        ([1.0, 2.0].as_slice(), FrfKind::Accelerance)
    );
}

#[test]
fn bad_frf_csvs_are_named() {
    let d = ReadOptions::default();
    assert_eq!(
        refusal("h.csv", b"f_hz,x1_re\n1,2\n", &d),
        "DIR/h.csv: line 1, column 2: the output \"x1\" has only _re; allowed: x1_re and x1_im, or x1_abs and x1_phase_deg"
    );
    assert_eq!(
        refusal("h.csv", b"f_hz,x1_re,x1_im,coherence\n1,2,3,4\n", &d),
        "DIR/h.csv: line 1, column 4: the column \"coherence\" is neither a frequency nor NAME_re, NAME_im, NAME_abs, NAME_phase_deg; allowed: f_hz, f_rad_s, f_rpm, f_cpm, and per output NAME_re,NAME_im or NAME_abs,NAME_phase_deg"
    );
    assert_eq!(
        refusal("h.csv", b"f_hz\n1\n", &d),
        "DIR/h.csv: line 1, column 2: no output column; allowed: per output NAME_re,NAME_im or NAME_abs,NAME_phase_deg"
    );
    assert_eq!(
        refusal("h.csv", b"f_hz,x_re,x_im\n1,0,0\n2,0,0\n2,0,0\n", &d),
        "DIR/h.csv: line 4, column 1: f = 2 after f = 2; the frequencies must be ≥ 0 and strictly increasing"
    );
    assert_eq!(
        refusal("h.csv", b"f_hz,x_re,x_im\n-1,0,0\n", &d),
        "DIR/h.csv: line 2, column 1: f = -1; the frequencies must be ≥ 0 and strictly increasing"
    );
    let rate = ReadOptions {
        rate_hz: Some(100.0),
        ..ReadOptions::default()
    };
    assert!(refusal("h.csv", b"f_hz,x_re,x_im\n1,0,0\n", &rate)
        .starts_with("DIR/h.csv: rate_hz = 100: a sampling rate is for time records"));
    let kind = ReadOptions {
        kind: Some(FrfKind::Mobility),
        ..ReadOptions::default()
    };
    assert!(refusal("r.csv", b"t,x\n0,1\n1,2\n", &kind).starts_with(
        "DIR/r.csv: kind = mobility: a kind (receptance, mobility, accelerance) is for FRFs"
    ));
}

#[test]
fn too_short_records_name_the_rule() {
    let r = beatlab::facade::TimeRecord {
        rate_hz: 10.0,
        channels: vec!["a".into(), "b".into()],
        data: vec![0.0; 2 * 30],
    };
    // n = 20 from p = 2: 20 + 10 + 1 = 31 samples.
    assert_eq!(r.minimum_samples(20), 31);
    assert!(r.check_orders(19).is_ok()); // 19 + 10 + 1 = 30
    let e = r.check_orders(20).unwrap_err().to_string();
    assert!(e.starts_with("the record has 30 samples, but 31 are needed: orders up to 20 from 2 channel(s) need n + ⌈n/p⌉ + 1 = 31 samples"), "{e}");
    let h = beatlab::facade::FrfRecord {
        frequencies_hz: (0..12).map(f64::from).collect(),
        outputs: vec!["x1".into(), "x2".into(), "x3".into()],
        kind: FrfKind::Receptance,
        values: vec![Default::default(); 36],
    };
    // n = 8 for p = 3: 8 + 1 + 3 = 12 lines.
    assert!(h.check_orders(8).is_ok());
    let e = h.check_orders(9).unwrap_err().to_string();
    assert!(
        e.starts_with("the FRF record has 12 frequency lines, but 13 are needed"),
        "{e}"
    );
    // A time column needs two samples for a rate.
    let (_d, path) = file("one.csv", b"t,x\n0,1\n");
    let e = load(&path, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.ends_with("one.csv has 1 sample, but 2 are needed: a time column gives a rate only from two samples or more"), "{e}");
}

#[test]
fn the_usual_spellings_of_the_time_column_are_the_times_in_seconds() {
    // The same three samples at 200 Hz, times in s or ms as the name says.
    for (head, step) in [
        ("t", 0.005),
        ("time", 0.005),
        ("Time", 0.005),
        ("T", 0.005),
        ("t_s", 0.005),
        ("time_s", 0.005),
        ("t [s]", 0.005),
        ("time [ms]", 5.0),
        ("t_ms", 5.0),
        ("TIME_ms", 5.0),
        ("Time [s]", 0.005),
        ("t_us", 5000.0),
    ] {
        let text = format!("{head},x1 [mm],x2\n0,1,2\n{step},3,4\n{},5,6\n", 2.0 * step);
        let (_d, path) = file("r.csv", text.as_bytes());
        let r = time(load(&path, &ReadOptions::default()).unwrap());
        assert_eq!(r.channels, ["x1", "x2"], "{head}");
        assert!(
            (r.rate_hz / 200.0 - 1.0).abs() < 1e-12,
            "{head}: {}",
            r.rate_hz
        );
        assert_eq!(r.data, [1e-3, 2.0, 3e-3, 4.0, 5e-3, 6.0], "{head}");
    }
    // A name that only starts like one is a channel: without a rate, refused
    // for the missing times.
    let e = refusal(
        "r.csv",
        b"t_x,tx,times\n0,1,2\n1,3,4\n",
        &ReadOptions::default(),
    );
    assert!(e.contains("has no times"), "{e}");
}

#[test]
fn two_time_columns_or_two_units_are_refused_naming_them() {
    let e = refusal(
        "r.csv",
        b"t,x1,time [ms]\n0,1,0\n1,2,1000\n",
        &ReadOptions::default(),
    );
    assert_eq!(
        e,
        "DIR/r.csv: line 1, column 3: two time columns: column 1 \"t\" and column 3 \"time [ms]\"; allowed: one time column: t or time (any case), with its unit in brackets (t [ms]) or after an underscore (t_s, time_ms); rename the others"
    );
    let e = refusal("r.csv", b"x1,t_ms [s]\n1,0\n2,1\n", &ReadOptions::default());
    assert!(
        e.starts_with(
            "DIR/r.csv: line 1, column 2: the time column \"t_ms [s]\" gives two units, ms and [s]"
        ),
        "{e}"
    );
}

#[test]
fn frf_units_in_the_header_are_converted_into_si_for_the_kind() {
    let at = |kind| ReadOptions {
        kind: Some(kind),
        ..ReadOptions::default()
    };
    // Receptance: mm/N on re/im, um/N on a magnitude (phase in degrees).
    let text = "f_hz,x1_re [mm/N],x1_im [mm/N],x2_abs [um/N],x2_phase_deg\n1,2,-3,4,90\n";
    let (_d, path) = file("h.csv", text.as_bytes());
    let r = frf(load(&path, &ReadOptions::default()).unwrap());
    let want = [(2e-3, -3e-3), (0.0, 4e-6)];
    for (z, (re, im)) in r.values.iter().zip(want) {
        assert!(
            (z.re - re).abs() < 1e-18 && (z.im - im).abs() < 1e-18,
            "{z}"
        );
    }
    // Mobility in mm/s/N, accelerance in m/s^2/N and in/s^2/lbf; an
    // angular receptance in rad/N/m.
    for (kind, unit, factor) in [
        (FrfKind::Mobility, "mm/s/N", 1e-3),
        (FrfKind::Accelerance, "m/s^2/N", 1.0),
        (
            FrfKind::Accelerance,
            "in/s^2/lbf",
            0.0254 / (0.45359237 * 9.80665),
        ),
        (FrfKind::Receptance, "rad/N/m", 1.0),
    ] {
        let text = format!("f_hz,q_re [{unit}],q_im [{unit}]\n1,5,7\n");
        let (_d, path) = file("h.csv", text.as_bytes());
        let r = frf(load(&path, &at(kind)).unwrap());
        let z = r.values[0];
        assert!(
            (z.re / (5.0 * factor) - 1.0).abs() < 1e-12
                && (z.im / (7.0 * factor) - 1.0).abs() < 1e-12,
            "{unit}: {z}"
        );
    }
}

#[test]
fn frf_units_of_the_wrong_dimension_or_on_one_part_are_refused() {
    let at = |kind| ReadOptions {
        kind: Some(kind),
        ..ReadOptions::default()
    };
    // A receptance unit for a mobility: the file, the column, the unit and
    // what the kind allows.
    let e = refusal(
        "h.csv",
        b"f_hz,x1_re [mm/N],x1_im [mm/N]\n1,2,3\n",
        &at(FrfKind::Mobility),
    );
    assert!(
        e.starts_with("DIR/h.csv: column 2 (\"x1_re [mm/N]\"): [mm/N] is ")
            && e.contains("; allowed: a mobility, velocity per force (m/s/N"),
        "{e}"
    );
    // g is the gram: a mass per force is no accelerance.
    let e = refusal(
        "h.csv",
        b"f_hz,a_re [g/N],a_im [g/N]\n1,2,3\n",
        &at(FrfKind::Accelerance),
    );
    assert!(
        e.starts_with("DIR/h.csv: column 2 (\"a_re [g/N]\"): [g/N] is ")
            && e.contains("g is the gram here"),
        "{e}"
    );
    let d = ReadOptions::default();
    let e = refusal("h.csv", b"f_hz,x_re [mm/N],x_im\n1,2,3\n", &d);
    assert_eq!(e, "DIR/h.csv: column 3 (\"x_im\"): no unit, but its pair \"x_re [mm/N]\" has one (it would be read as SI); allowed: a unit on both NAME_re and NAME_im, or on neither (SI)");
    let e = refusal("h.csv", b"f_hz,x_re [mm/N],x_im [m/N]\n1,2,3\n", &d);
    assert!(
        e.contains("[m/N] differs from [mm/N] of the real part"),
        "{e}"
    );
    let e = refusal("h.csv", b"f_hz,x_abs [mm/N],x_phase_deg [deg]\n1,2,3\n", &d);
    assert!(
        e.contains("column 3 (\"x_phase_deg [deg]\"): [deg] on a phase column"),
        "{e}"
    );
    let e = refusal("h.csv", b"f_hz [Hz],x_re,x_im\n1,2,3\n", &d);
    assert!(
        e.contains("column 1 (\"f_hz [Hz]\"): [Hz] on the frequency column"),
        "{e}"
    );
    let e = refusal(
        "h.csv",
        b"f_hz,x_re [furlong/N],x_im [furlong/N]\n1,2,3\n",
        &d,
    );
    assert!(
        e.starts_with("DIR/h.csv: column 2 (\"x_re [furlong/N]\"): "),
        "{e}"
    );
}

/// A sine of amplitude `a` (V) at 2000 samples per period over 3 periods,
/// limited to ±1 V by the recorder and quantised to 16 bits over ±1 V
/// (q = 2/65536 V), in volts.
fn recorded_sine(a: f64) -> Vec<f64> {
    let q = 2.0 / 65536.0;
    (0..6000)
        .map(|k| {
            let x = a * (std::f64::consts::TAU * k as f64 / 2000.0 + 0.1).sin();
            (x.clamp(-1.0, 1.0) / q).round() * q
        })
        .collect()
}

#[test]
fn a_quantised_oversampled_sine_is_not_clipped_and_a_clipped_one_is() {
    // Clean, 0.9 of full scale: its peak code is held for ~5 samples (a
    // run the rule of three alone took for clipping), and left one quantum
    // at a time.
    let clean = recorded_sine(0.9);
    let top = clean.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let longest = clean.split(|v| *v != top).map(<[f64]>::len).max().unwrap();
    assert!(longest >= 3, "{longest}");
    let read =
        Measurement::from_samples("clean", clean, vec!["v".into()], 2000.0, ClipCheck::Refuse);
    assert!(read.is_ok(), "{}", read.err().unwrap());
    // Driven to 1.2 of full scale: flat tops at ±1 V, left with a step of
    // 27 quanta in the sample beside: ~370 samples at the rail per top
    // against ~2 in the band beside it. Refused at the first top.
    let m = match Measurement::from_samples(
        "clipped",
        recorded_sine(1.2),
        vec!["v".into()],
        2000.0,
        ClipCheck::Refuse,
    ) {
        Ok(_) => panic!("a clipped sine was read"),
        Err(e) => e.to_string(),
    };
    assert!(
        m.starts_with("clipped: sample ")
            && m.contains("channel \"v\" stays at its largest value 1 for "),
        "{m}"
    );
    // Coarse: 4 bits (range 15 quanta < 256) cannot tell a smooth peak
    // from a clipped one: a run of 3 at the extreme is clipping, as before.
    let coarse: Vec<f64> = (0..200)
        .map(|k| ((0.9 * (std::f64::consts::TAU * k as f64 / 100.0).sin()) * 7.0).round())
        .collect();
    assert!(Measurement::from_samples(
        "coarse",
        coarse,
        vec!["v".into()],
        100.0,
        ClipCheck::Refuse
    )
    .is_err());
}
