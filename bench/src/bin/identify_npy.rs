//! beatlab's side of `bench/identify.sh` until `beatlab identify` exists:
//! reads a samples × channels float64 `.npy`, runs `facade::identify` (ERA
//! or SSI-cov, orders 2 … n_max in 2s, every other option at its default)
//! and prints the modes as JSON with the time after start-up.
//!
//!     identify_npy RECORD.npy RATE_HZ [era|ssi-cov] [--max-order 40]

use beatlab::facade::{identify, IdentifyOptions, Measurement, Method, Orders, TimeRecord};
use std::time::Instant;

fn main() {
    let t0 = Instant::now();
    let args: Vec<String> = std::env::args().collect();
    let (path, rate_hz) = (&args[1], args[2].parse::<f64>().expect("RATE_HZ"));
    let method = match args.get(3).map(String::as_str) {
        Some("ssi-cov") => Method::SsiCov,
        _ => Method::Era,
    };
    let max = args
        .iter()
        .position(|a| a == "--max-order")
        .map_or(40, |i| args[i + 1].parse().expect("--max-order N"));
    let bytes = std::fs::read(path).expect("read the record");
    let header = beatlab::npy::parse_header(&bytes).expect("a float64 C-order .npy");
    let channels = header.shape[1];
    let data: Vec<f64> = bytes[header.data_offset..]
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
        .collect();
    let record = TimeRecord {
        rate_hz,
        channels: (1..=channels).map(|j| format!("y{j}")).collect(),
        data,
    };
    let options = IdentifyOptions {
        method: Some(method),
        orders: Orders::new(2, max, 2).expect("orders"),
        ..IdentifyOptions::default()
    };
    let result = identify(&Measurement::Time(record), &options).expect("identify");
    let modes: Vec<serde_json::Value> = result
        .modes
        .iter()
        .map(|m| {
            serde_json::json!({
                "frequency_hz": m.undamped_frequency_hz,
                "damping_ratio": m.damping_ratio,
                "mpc": m.mpc,
                "stable_orders": m.stable_orders,
                "sigma_frequency_hz": m.uncertainty.frequency_hz,
            })
        })
        .collect();
    println!(
        "{}",
        serde_json::json!({
            "method": result.method,
            "modes": modes,
            "seconds": t0.elapsed().as_secs_f64(),
        })
    );
}
