//! The explorer on other models, in a real browser: a fixed–fixed chain of
//! 100 masses stays interactive (its update latency is measured, its f1 is
//! the closed form ω1 = 2√(k/m)·sin(π/(2(n+1))) and the library's), and a
//! model whose parameters make K indefinite shows the library's reason in
//! `#check-status` without a crash, and recovers.

use std::fmt::Write as _;

use crate::browser::cdp::Page;
use crate::browser::explorer::{self, last_set, page_f1, wait_ready};
use crate::browser::notice;

/// The chain's size.
const N: usize = 100;

/// A fixed–fixed chain of `n` masses m = 1 kg and `n + 1` springs
/// k = 100 N/m, in the model format of docs/GUIDE.md ("Model files").
fn chain(n: usize) -> String {
    let names: Vec<String> = (1..=n).map(|i| format!("\"x{i}\"")).collect();
    let mut toml = format!(
        "name = \"chain{n}\"\ncoordinates = [{}]\n\n[parameters]\nm = \"1 kg\"\nk = \"100 N/m\"\n",
        names.join(", ")
    );
    for i in 1..=n {
        write!(
            toml,
            "\n[[inertia]]\nvalue = \"m\"\nvelocity = {{ x{i} = 1 }}\n"
        )
        .unwrap();
    }
    write!(
        toml,
        "\n[[spring]]\nvalue = \"k\"\nstretch = {{ x1 = 1 }}\n"
    )
    .unwrap();
    for i in 1..n {
        write!(
            toml,
            "\n[[spring]]\nvalue = \"k\"\nstretch = {{ x{i} = -1, x{} = 1 }}\n",
            i + 1
        )
        .unwrap();
    }
    write!(
        toml,
        "\n[[spring]]\nvalue = \"k\"\nstretch = {{ x{n} = -1 }}\n"
    )
    .unwrap();
    toml
}

/// f1 of the chain in Hz: ω1/(2π), ω1 = 2√(k/m)·sin(π/(2(n+1))).
fn chain_f1_hz(n: usize, k: f64, m: f64) -> f64 {
    2.0 * (k / m).sqrt() * (std::f64::consts::PI / (2.0 * (n as f64 + 1.0))).sin()
        / (2.0 * std::f64::consts::PI)
}

/// The leading number of a value the page sent ("123.4 N/m" → 123.4).
fn number(text: &str) -> f64 {
    text.split_whitespace()
        .next()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("{text:?} has no number"))
}

/// A 100-DOF model's analyses can outlast the server's 2 s wait for a free
/// analysis (a superseded request's analysis still runs): the page retries
/// the 503 busy answers, which are therefore not problems here.
#[test]
fn a_100_dof_chain_stays_interactive() {
    let test = "explore 100 DOF";
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("chain100.toml");
    std::fs::write(&model, chain(N)).unwrap();
    let path = model.to_str().unwrap();
    let Some((_server, mut page)) = explorer::open(test, &[path]) else {
        return;
    };
    assert_eq!(
        explorer::problems_but(&mut page, &[501, 503]),
        Vec::<String>::new()
    );
    let f1: f64 = page_f1(&mut page).parse().unwrap();
    let exact = chain_f1_hz(N, 100.0, 1.0);
    assert!(
        (f1 - exact).abs() <= 1e-9 * exact,
        "f1 {f1} Hz, closed form {exact} Hz"
    );
    let mut latencies = Vec::new();
    page.focus("input[type=range][data-param=k]").unwrap();
    for _ in 0..3 {
        let before = page_f1(&mut page);
        let from = page.events().len();
        page.eval("delete document.body.dataset.latencyMs").unwrap();
        page.press("ArrowRight").unwrap();
        let after = explorer::wait_f1_change(&mut page, test, &before);
        let ms = page.attribute("body", "data-latency-ms").unwrap();
        latencies.push(
            ms.as_str()
                .and_then(|s| s.parse::<f64>().ok())
                .unwrap_or_else(|| panic!("data-latency-ms = {ms}")),
        );
        let set = last_set(&mut page, from, "/api/update");
        assert_eq!(
            after,
            explorer::f1_text(&explorer::modes_json(path, &set)),
            "f1 after {set:?}"
        );
        let k = number(&set.iter().find(|(n, _)| n == "k").expect("k sent").1);
        let exact = chain_f1_hz(N, k, 1.0);
        let after: f64 = after.parse().unwrap();
        assert!(
            (after - exact).abs() <= 1e-9 * exact,
            "k = {k}: f1 {after} Hz, closed form {exact} Hz"
        );
    }
    latencies.sort_by(f64::total_cmp);
    notice(&format!(
        "explorer latency in the browser ({N}-DOF chain): slider move median {:.1} ms (of {latencies:?})",
        latencies[1]
    ));
    assert!(
        latencies.iter().all(|ms| *ms > 0.0 && *ms < 60_000.0),
        "{latencies:?}"
    );
    assert_eq!(
        explorer::problems_but(&mut page, &[501, 503]),
        Vec::<String>::new()
    );
}

/// Two unit masses with K = [[k, kc], [kc, k]]: positive definite while
/// |kc| < k, indefinite beyond (eigenvalues k ± kc).
const COUPLING: &str = r#"name = "coupling"
coordinates = ["x1", "x2"]
mass_matrix = [[1, 0], [0, 1]]
stiffness_matrix = [["k", "kc"], ["kc", "k"]]

[parameters]
k = "100 N/m"
kc = "50 N/m"
"#;

/// Types `text` into the field of parameter `name` and commits it (Enter).
fn type_value(page: &mut Page, name: &str, text: &str) {
    let field = format!("input[data-param-value={name}]");
    page.focus(&field).unwrap();
    page.eval(&format!("document.querySelector('{field}').select()"))
        .unwrap();
    page.type_text(text).unwrap();
    page.press("Enter").unwrap();
}

#[test]
fn a_model_failing_its_checks_shows_why_and_recovers() {
    let test = "explore failing model";
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("coupling.toml");
    std::fs::write(&model, COUPLING).unwrap();
    let Some((_server, mut page)) = explorer::open(test, &[model.to_str().unwrap()]) else {
        return;
    };
    let good = page_f1(&mut page);
    type_value(&mut page, "kc", "300");
    page.wait_until(
        "document.body.dataset.state === 'error'",
        explorer::READY,
        "the error state",
    )
    .unwrap();
    let status = page
        .eval("document.querySelector('#check-status').textContent")
        .unwrap();
    assert!(
        status
            .as_str()
            .unwrap()
            .contains("not positive semidefinite"),
        "#check-status: {status}"
    );
    // The failure is an HTTP error of /api/modes (the library's message) and
    // nothing else: no uncaught exception, no console error.
    assert_eq!(
        explorer::problems_except(&mut page, &["/api/"]),
        Vec::<String>::new()
    );
    // Back to a stable coupling: the page works again.
    type_value(&mut page, "kc", "50");
    let again = explorer::wait_f1_change(&mut page, test, "none");
    assert_eq!(again, good);
    wait_ready(&mut page, test);
}

/// Every number of the modal table of a damped model (ω, f, T of each mode;
/// ζ and f_d of each damped mode; T_b) carries in `data-value` the text of
/// `beatlab modes --json` for that number, exactly; and the page's reader of
/// those texts (rawjson.js) takes a key only where it is one (not a
/// key-like text inside a string) and gives no text for a value written two
/// ways.
#[test]
fn the_modal_tables_numbers_are_the_librarys_texts() {
    let test = "explore damped table";
    let model = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/paper-damped.toml"
    );
    let Some((_server, mut page)) = explorer::open(test, &[model]) else {
        return;
    };
    let cells = page
        .eval(
            "JSON.stringify([...document.querySelectorAll('#modal-table td[data-value]')]\
             .map(td => [td.dataset.field, td.dataset.mode, td.dataset.value]))",
        )
        .unwrap();
    let cells: Vec<(String, String, String)> =
        serde_json::from_str(cells.as_str().expect("a JSON text")).unwrap();
    let json = explorer::modes_json(model, &[]);
    let modes: serde_json::Value = serde_json::from_str(&json).unwrap();
    let mut want: Vec<(String, String, f64)> = Vec::new();
    let damped = modes["damped"]["modes"].as_array().expect("damped modes");
    for (m, d) in modes["modes"].as_array().unwrap().iter().zip(damped) {
        let index = m["index"].as_u64().expect("a mode index").to_string();
        for (holder, key) in [
            (m, "omega_rad_s"),
            (m, "frequency_hz"),
            (m, "period_s"),
            (d, "damping_ratio"),
            (d, "damped_frequency_hz"),
        ] {
            want.push((key.into(), index.clone(), holder[key].as_f64().unwrap()));
        }
    }
    want.push((
        "beat_period_s".into(),
        "beat".into(),
        modes["beat_period_s"].as_f64().unwrap(),
    ));
    assert_eq!(cells.len(), want.len(), "{cells:?}");
    for ((field, mode, text), (key, index, value)) in cells.iter().zip(&want) {
        assert_eq!((field, mode), (key, index));
        // The text is the one the CLI printed after that key (pretty JSON)…
        assert!(
            json.contains(&format!("\"{key}\": {text}")),
            "{key} of mode {mode}: {text} is not a text of `modes --json`"
        );
        // … and it is that number.
        assert_eq!(text.parse::<f64>().unwrap(), *value, "{key} of mode {mode}");
    }
    let hostile = page
        .eval(
            r#"import('/assets/rawjson.js').then(m => {
                 const s = m.parseKeepingRaw('{"name":"{\\"f\\":5.00,","f":5.0}');
                 const two = m.parseKeepingRaw('{"a":[{"f":1.0},{"f":1.00}]}');
                 return JSON.stringify([m.rawOf(s, 'f', 5), m.rawOf(two, 'f', 1) ?? null]);
               })"#,
        )
        .unwrap();
    assert_eq!(hostile.as_str(), Some(r#"["5.0",null]"#));
    assert_eq!(
        explorer::problems_but_unbuilt(&mut page),
        Vec::<String>::new()
    );
}

/// A model of numbers only (no parameters) loads clean: its sweep, map and
/// design figures say why they are empty and nothing is asked of them; and
/// its table's ω1 = √(100 N/m / 1 kg) = 10 rad/s exactly is the library's
/// text "10.0", where JavaScript would print "10".
#[test]
fn a_model_without_parameters_loads_clean_and_keeps_the_librarys_texts() {
    let test = "explore model without parameters";
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole.toml");
    std::fs::write(&whole, WHOLE).unwrap();
    let Some((_server, mut page)) = explorer::open(test, &[whole.to_str().unwrap()]) else {
        return;
    };
    let omega = page
        .attribute(
            "#modal-table td[data-field=omega_rad_s][data-mode='1']",
            "data-value",
        )
        .unwrap();
    assert_eq!(omega.as_str(), Some("10.0"));
    assert!(explorer::modes_json(whole.to_str().unwrap(), &[]).contains("\"omega_rad_s\": 10.0,"));
    // A model of numbers only has no parameter to sweep, map or tune: those
    // figures say so, no update asks them, and nothing fails.
    let asked: Vec<serde_json::Value> = page
        .requests(0)
        .into_iter()
        .filter(|(_, url, _)| url.ends_with("/api/update"))
        .map(|(_, _, body)| serde_json::from_str(&body.expect("a body")).unwrap())
        .collect();
    assert!(!asked.is_empty(), "the page asked no update");
    for body in &asked {
        for member in ["sweep", "map", "tune"] {
            assert!(
                body.get(member).is_none(),
                "an update asked {member}: {body}"
            );
        }
    }
    for figure in ["sweep", "map", "tune"] {
        let why = page
            .eval(&format!(
                "document.querySelector('[data-status={figure}]').textContent"
            ))
            .unwrap();
        assert!(
            why.as_str()
                .unwrap_or("")
                .contains("whole has no parameters to vary"),
            "#{figure}: {why}"
        );
    }
    assert_eq!(
        explorer::problems_but_unbuilt(&mut page),
        Vec::<String>::new()
    );
}

/// Two uncoupled unit masses on 100 and 400 N/m: ω = 10 and 20 rad/s, exactly.
const WHOLE: &str = r#"name = "whole"
coordinates = ["x1", "x2"]
mass_matrix = [[1, 0], [0, 1]]
stiffness_matrix = [[100, 0], [0, 400]]
"#;
