//! Round trips between what the CLI writes and what identify reads
//! (issue 30): `simulate --sensors/--noise-snr-db` → measurement.csv and
//! measurement.npy → `Measurement::load` gives the library's record, bit for
//! bit; `frf` → frf.csv → `Measurement::load` gives the library's H, bit
//! for bit (re/im), with frequencies in any `--units`.

mod common;

use beatlab::facade::{
    Frequencies, FrfKind, FrfOptions, Measurement, ReadOptions, SensorKind, SensorOptions,
    SimulateOptions, Spacing, Study,
};
use common::{beatlab, fails};

#[test]
fn simulate_measurement_files_read_back_to_the_same_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("d");
    let status = beatlab()
        .args(["simulate", "paper", "--duration", "2", "--sensors", "x2,x1"])
        .args([
            "--sensor-kind",
            "acceleration",
            "--noise-snr-db",
            "30",
            "--seed",
            "5",
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    // The same run in the library.
    let sim = Study::load("paper")
        .unwrap()
        .simulate(&SimulateOptions {
            duration_s: 2.0,
            sensors: Some(SensorOptions {
                sensors: vec!["x2".into(), "x1".into()],
                kind: SensorKind::Acceleration,
                noise_snr_db: Some(30.0),
                seed: 5,
            }),
            ..SimulateOptions::new(beatlab::facade::default_x0(2))
        })
        .unwrap();
    let want = sim.measurement.unwrap().record;
    let Measurement::Time(csv) =
        Measurement::load(out.join("measurement.csv"), &ReadOptions::default()).unwrap()
    else {
        panic!("a time record")
    };
    assert_eq!(csv.channels, ["a2", "a1"]);
    assert_eq!(csv.data, want.data);
    // The rate from the times k·Δt: 1/Δt to rounding.
    assert!(
        (csv.rate_hz - want.rate_hz).abs() <= 1e-12 * want.rate_hz,
        "{}",
        csv.rate_hz
    );
    let npy_options = ReadOptions {
        rate_hz: Some(want.rate_hz),
        ..ReadOptions::default()
    };
    let Measurement::Time(npy) =
        Measurement::load(out.join("measurement.npy"), &npy_options).unwrap()
    else {
        panic!("a time record")
    };
    assert_eq!((npy.data, npy.rate_hz), (want.data, want.rate_hz));
    // measurement.json: the levels the library reports.
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("measurement.json")).unwrap()).unwrap();
    assert_eq!(json["kind"], "acceleration");
    assert_eq!(json["seed"], 5);
    assert_eq!(json["channels"][0]["channel"], "a2");
}

#[test]
fn frf_csv_reads_back_to_the_same_numbers_in_any_unit() {
    let dir = tempfile::tempdir().unwrap();
    let study = Study::load("paper").unwrap();
    let outputs = ["x1".to_string(), "x2".to_string()];
    let options = FrfOptions {
        kind: FrfKind::Mobility,
        ..FrfOptions::new(
            "x1",
            &outputs,
            Frequencies::Range {
                start_hz: 0.1,
                stop_hz: 20.0,
                count: 150,
                spacing: Spacing::Linear,
            },
        )
    };
    let want = study.frf(&options).unwrap();
    for units in ["hz", "rpm", "rad/s"] {
        let out = dir.path().join(units.replace('/', "_"));
        let run = beatlab()
            .args(["frf", "paper", "--input", "x1", "--output", "x1", "x2"])
            .args([
                "--freq",
                "0.1:20:150",
                "--kind",
                "mobility",
                "--units",
                units,
            ])
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let read = ReadOptions {
            kind: Some(FrfKind::Mobility),
            ..ReadOptions::default()
        };
        let Measurement::Frf(h) = Measurement::load(out.join("frf.csv"), &read).unwrap() else {
            panic!("FRFs")
        };
        assert_eq!(h.outputs, outputs);
        assert_eq!(h.kind, FrfKind::Mobility);
        for (k, (f, f0)) in h
            .frequencies_hz
            .iter()
            .zip(&want.frequencies_hz)
            .enumerate()
        {
            // Hz is written as computed; rpm and rad/s are converted and back.
            let tol = if units == "hz" { 0.0 } else { 4e-16 * f0 };
            assert!((f - f0).abs() <= tol, "{units}: line {k}: {f} vs {f0}");
            for (j, column) in want.values.iter().enumerate() {
                let (got, want) = (h.values[k * 2 + j], column[k]);
                assert_eq!((got.re, got.im), (want.re, want.im), "{units}: {k}, {j}");
            }
        }
    }
}

#[test]
fn seed_without_noise_is_refused() {
    fails(
        &["simulate", "paper", "--seed", "3", "--out", "d"],
        &["--noise-snr-db"],
    );
}
