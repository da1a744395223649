//! Request latency of the explorer's API (issue 29): each route answered
//! by an in-process `beatlab_explore::Server` on loopback, over one
//! kept-alive HTTP/1.1 connection as the page's fetches use — the time
//! from the first byte of the request written to the last byte of the
//! answer read (the compute, the JSON and the transfer; not the browser's
//! parse or drawing). Per route the median and the 95th percentile of
//! repeated requests, on the paper's model and on a 100-mass chain.
//!
//! Run under the bench lock: `flock /work/wt/bench.lock bench/explore.sh`
//! (or `cargo bench -p beatlab-bench --bench explore`).

use beatlab_explore::{ExploreOptions, Limits, Server};

/// The binary's allocator (`beatlab::alloc`), so the routes cost what
/// `beatlab explore` makes them cost.
#[global_allocator]
static ALLOCATOR: beatlab::alloc::Allocator = beatlab::alloc::Allocator;
use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::{Duration, Instant};

/// One request: (label, method, path, body).
type Case = (&'static str, &'static str, &'static str, String);

fn main() {
    let chain = std::env::temp_dir().join("beatlab-bench-chain100.toml");
    std::fs::write(&chain, chain_toml(100)).expect("the chain's file");
    let paper_cases: Vec<Case> = vec![
        ("model", "GET", "/api/model", String::new()),
        ("modes (slider move)", "POST", "/api/modes", r#"{"set": {"c1": "2500 N/m"}}"#.into()),
        (
            "simulate 10 s, dt 4 ms",
            "POST",
            "/api/simulate",
            r#"{"set": {"c1": "2500 N/m"}, "duration_s": 10, "dt_s": 0.004}"#.into(),
        ),
        (
            "map 200 × 200",
            "POST",
            "/api/map",
            r#"{"set": {"c1": "2500 N/m"}, "x": "c1=1000:4000:200", "y": "c3=100:2000:200"}"#.into(),
        ),
        (
            "sweep 400 points",
            "POST",
            "/api/sweep",
            r#"{"set": {"c1": "2500 N/m"}, "param": "c3=100:20000:400"}"#.into(),
        ),
        (
            "frf 500 points",
            "POST",
            "/api/frf",
            r#"{"input": "x1", "outputs": ["x1", "x2"], "from_hz": 0.1, "to_hz": 10, "points": 500}"#
                .into(),
        ),
        (
            "tune T_b = 4 s",
            "POST",
            "/api/tune",
            r#"{"vary": ["c3=100:20000"], "targets": ["beat-period=4s"]}"#.into(),
        ),
        ("model.toml", "POST", "/api/model.toml", r#"{"set": {"c1": "2500 N/m"}}"#.into()),
        // A slider move of the page (c2 one step), as it asks it: the
        // figures on screen at the page's top, then every figure.
        ("update: page top (modes, simulate)", "POST", "/api/update", page_update(&["modes", "simulate"])),
        ("update: every figure (6 analyses)", "POST", "/api/update", page_update(&PAGE_MEMBERS.map(|(n, _)| n))),
    ];
    let paper_cases: Vec<Case> = paper_cases
        .into_iter()
        .chain(PAGE_MEMBERS.iter().map(|(name, member)| {
            let rest = member.trim_start_matches('{').trim_end_matches('}').trim();
            let body = if rest.is_empty() {
                format!(r#"{{"set": {PAGE_SET}}}"#)
            } else {
                format!(r#"{{"set": {PAGE_SET}, {rest}}}"#)
            };
            let (path, label) = single_path(name);
            (label, "POST", path, body)
        }))
        .collect();
    let chain_cases: Vec<Case> = vec![
        ("model", "GET", "/api/model", String::new()),
        (
            "modes (slider move)",
            "POST",
            "/api/modes",
            r#"{"set": {"k": "120 N/m"}}"#.into(),
        ),
        (
            "simulate 10 s, dt 4 ms",
            "POST",
            "/api/simulate",
            r#"{"set": {"k": "120 N/m"}, "duration_s": 10, "dt_s": 0.004}"#.into(),
        ),
        // (No map: one 10 × 10 map of 100 coordinates takes seconds in the
        // library's general path; bench/README.md.)
        (
            "sweep 40 points, 6 modes",
            "POST",
            "/api/sweep",
            r#"{"param": "k=50:200:40", "sparse": true, "count": 6}"#.into(),
        ),
    ];
    println!("| model | route | answer (bytes) | median (ms) | p95 (ms) | requests |");
    println!("|---|---|---|---|---|---|");
    for (model, cases) in [("paper", paper_cases), ("chain n = 100", chain_cases)] {
        let source = if model == "paper" {
            "paper".to_string()
        } else {
            chain.to_string_lossy().into_owned()
        };
        let limits = Limits::for_this_machine();
        let server = Server::bind(&ExploreOptions {
            model: source,
            port: 0,
            limits,
            ..ExploreOptions::default()
        })
        .expect("the server binds");
        let (addr, stopper) = (server.addr(), server.stopper());
        let thread = std::thread::spawn(move || server.run());
        let mut conn = TcpStream::connect(addr).expect("connect");
        conn.set_nodelay(true).unwrap();
        let host = addr.to_string();
        for (label, method, path, body) in &cases {
            let raw = request(&host, method, path, body);
            let (status, size) = exchange(&mut conn, &raw);
            assert_eq!(status, 200, "{model} {label}");
            let mut times = Vec::new();
            let begun = Instant::now();
            while times.len() < 5 || (times.len() < 300 && begun.elapsed() < Duration::from_secs(3))
            {
                let t = Instant::now();
                let _ = exchange(&mut conn, &raw);
                times.push(t.elapsed().as_secs_f64() * 1e3);
            }
            times.sort_by(f64::total_cmp);
            let pick = |q: f64| times[((times.len() - 1) as f64 * q).round() as usize];
            println!(
                "| {model} | {label} | {size} | {:.2} | {:.2} | {} |",
                pick(0.5),
                pick(0.95),
                times.len()
            );
        }
        stopper.stop();
        let _ = thread.join();
    }
}

/// The overrides of the page's slider move (c2 one step up).
const PAGE_SET: &str = r#"{"c2": "2100 N/m"}"#;

/// What the page asks per analysis on the paper's model (requests.js, its
/// defaults: a 10 s run of 1200 samples, a 200-point log sweep of c3, a
/// 100 × 100 log map of c1 × c3, an 800-point FRF, T_b = 4 s by c3).
const PAGE_MEMBERS: [(&str, &str); 6] = [
    ("modes", "{}"),
    (
        "simulate",
        r#"{"x0": [0.01, 0], "v0": [0, 0], "duration_s": 10, "dt_s": 0.0083, "series": ["x", "coordinate_energy_j", "envelope", "spectra"]}"#,
    ),
    (
        "sweep",
        r#"{"param": "c3=300:30000:200", "log": true, "layout": "columns"}"#,
    ),
    (
        "map",
        r#"{"x": "c1=200:20000:100", "y": "c3=300:30000:100", "quantity": "beat-period", "log": ["x", "y"]}"#,
    ),
    (
        "frf",
        r#"{"input": "x1", "outputs": ["x1", "x2"], "from_hz": 0.0214, "to_hz": 8.57, "points": 800}"#,
    ),
    (
        "tune",
        r#"{"vary": ["c3=300:30000"], "targets": ["beat-period=4s"]}"#,
    ),
];

/// The single route of a member and its label in the table.
fn single_path(name: &str) -> (&'static str, &'static str) {
    match name {
        "modes" => ("/api/modes", "page's modes, alone"),
        "simulate" => ("/api/simulate", "page's simulate (1200 samples), alone"),
        "sweep" => ("/api/sweep", "page's sweep (200 points), alone"),
        "map" => ("/api/map", "page's map (100 × 100), alone"),
        "frf" => ("/api/frf", "page's frf (800 points), alone"),
        _ => ("/api/tune", "page's tune, alone"),
    }
}

/// The body of `POST /api/update` with the page's `members`.
fn page_update(members: &[&str]) -> String {
    let parts: Vec<String> = PAGE_MEMBERS
        .iter()
        .filter(|(n, _)| members.contains(n))
        .map(|(n, m)| format!("\"{n}\": {m}"))
        .collect();
    format!(r#"{{"set": {PAGE_SET}, {}}}"#, parts.join(", "))
}

fn request(host: &str, method: &str, path: &str, body: &str) -> Vec<u8> {
    let mut raw = format!("{method} {path} HTTP/1.1\r\nHost: {host}\r\n");
    if method == "POST" {
        raw.push_str(&format!(
            "Origin: http://{host}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n",
            body.len()
        ));
    }
    raw.push_str("\r\n");
    raw.push_str(body);
    raw.into_bytes()
}

/// Writes `raw`, reads one answer: (status, body bytes).
fn exchange(conn: &mut TcpStream, raw: &[u8]) -> (u16, usize) {
    conn.write_all(raw).expect("send");
    let mut buf = Vec::with_capacity(1 << 16);
    let mut chunk = vec![0u8; 1 << 16];
    let head_end = loop {
        if let Some(i) = buf.windows(4).position(|w| w == b"\r\n\r\n") {
            break i;
        }
        let n = conn.read(&mut chunk).expect("read");
        assert!(n > 0, "closed");
        buf.extend_from_slice(&chunk[..n]);
    };
    let head = String::from_utf8_lossy(&buf[..head_end]).to_string();
    let status: u16 = head
        .split(' ')
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let length: usize = head
        .lines()
        .find_map(|l| {
            let (n, v) = l.split_once(':')?;
            n.eq_ignore_ascii_case("content-length")
                .then(|| v.trim().parse().ok())?
        })
        .expect("Content-Length");
    let mut have = buf.len() - head_end - 4;
    while have < length {
        let n = conn.read(&mut chunk).expect("read");
        assert!(n > 0, "closed");
        have += n;
    }
    (status, length)
}

/// A fixed–fixed chain of `n` masses m = 1 kg and n + 1 springs k = 100 N/m.
fn chain_toml(n: usize) -> String {
    let mut s =
        format!(
        "name = \"chain{n}\"\ncoordinates = [{}]\n\n[parameters]\nm = \"1 kg\"\nk = \"100 N/m\"\n",
        (1..=n).map(|i| format!("\"x{i}\"")).collect::<Vec<_>>().join(", ")
    );
    for i in 1..=n {
        s.push_str(&format!(
            "[[inertia]]\nvalue = \"m\"\nvelocity = {{ x{i} = 1 }}\n"
        ));
    }
    s.push_str("[[spring]]\nvalue = \"k\"\nstretch = { x1 = 1 }\n");
    for i in 1..n {
        s.push_str(&format!(
            "[[spring]]\nvalue = \"k\"\nstretch = {{ x{i} = -1, x{} = 1 }}\n",
            i + 1
        ));
    }
    s.push_str(&format!(
        "[[spring]]\nvalue = \"k\"\nstretch = {{ x{n} = -1 }}\n"
    ));
    s
}
