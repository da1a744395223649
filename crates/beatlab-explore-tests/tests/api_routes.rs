//! Every route over real HTTP on loopback: the page, the assets, the icon,
//! the API's answers (`/api/modes` byte for byte the CLI's `--json`), 404
//! for any other path, and the headers every response carries.

use crate::api_support::{beatlab, Served};

const CSP: &str = "default-src 'none'; script-src 'self'; style-src 'self'; \
                   img-src 'self' data: blob:; connect-src 'self'; base-uri 'none'; \
                   form-action 'none'; frame-ancestors 'none'";

/// The headers of every response, as the issue states them.
fn assert_security_headers(a: &crate::api_support::Answer) {
    assert_eq!(a.header("content-security-policy"), Some(CSP));
    assert_eq!(a.header("x-content-type-options"), Some("nosniff"));
    assert_eq!(a.header("referrer-policy"), Some("no-referrer"));
    assert!(a.header("cache-control").is_some());
}

#[test]
fn the_page_is_the_embedded_index_html() {
    let s = Served::paper();
    assert_eq!(s.url, format!("http://127.0.0.1:{}/", s.addr.port()));
    let a = s.get("/");
    assert_eq!(a.status, 200);
    assert_eq!(a.header("content-type"), Some("text/html; charset=utf-8"));
    assert_eq!(
        a.body,
        include_bytes!("../../beatlab-explore/src/assets/index.html")
    );
    assert_security_headers(&a);
    // Revalidated by its tag: a second request with it is 304, empty.
    let tag = a.header("etag").expect("an ETag").to_string();
    let again = crate::api_support::send(
        s.addr,
        format!(
            "GET / HTTP/1.1\r\nHost: {}\r\nIf-None-Match: {tag}\r\nConnection: close\r\n\r\n",
            s.host()
        )
        .as_bytes(),
    );
    assert_eq!(again.status, 304);
    assert!(again.body.is_empty());
}

#[test]
fn every_asset_is_served_with_its_type_and_the_icon_under_both_names() {
    let s = Served::paper();
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../beatlab-explore/src/assets");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        if name.starts_with('.') || !path.is_file() {
            continue;
        }
        let a = s.get(&format!("/assets/{name}"));
        assert_eq!(a.status, 200, "{name}");
        assert_eq!(a.body, std::fs::read(&path).unwrap(), "{name}");
        let ext = name.rsplit('.').next().unwrap();
        let expected = match ext {
            "html" => "text/html; charset=utf-8",
            "js" | "mjs" => "text/javascript; charset=utf-8",
            "css" => "text/css; charset=utf-8",
            "svg" => "image/svg+xml",
            "ico" => "image/x-icon",
            "png" => "image/png",
            _ => continue,
        };
        assert_eq!(a.header("content-type"), Some(expected), "{name}");
        assert_security_headers(&a);
    }
    if dir.join("favicon.svg").exists() {
        for icon in ["/favicon.svg", "/favicon.ico"] {
            let a = s.get(icon);
            assert_eq!(a.status, 200, "{icon}");
            assert!(a.header("content-type").unwrap().starts_with("image/"));
        }
    }
}

#[test]
fn any_other_path_is_404_json_and_a_wrong_method_405() {
    let s = Served::paper();
    for path in [
        "/nope",
        "/index.html/",
        "/assets/",
        "/assets/../Cargo.toml",
        "/assets/%2e%2e/lib.rs",
        "/api/",
        "/api/modes/",
        "/API/modes",
    ] {
        let a = s.get(path);
        assert_eq!(a.status, 404, "{path}");
        assert_eq!(a.header("content-type"), Some("application/json"));
        assert!(a.error().contains(path), "{path}");
        assert_security_headers(&a);
    }
    let a = s.get("/api/modes");
    assert_eq!(a.status, 405);
    assert_eq!(a.header("allow"), Some("POST"));
    let a = s.post("/api/model", "{}");
    assert_eq!(a.status, 405);
    assert_eq!(a.header("allow"), Some("GET, HEAD"));
}

#[test]
fn the_model_describes_the_parameters_the_coordinates_and_the_limits() {
    let s = Served::paper();
    let a = s.get("/api/model");
    assert_eq!(a.status, 200);
    assert_eq!(a.header("cache-control"), Some("no-store"));
    let v = a.json();
    assert_eq!(v["model"], "paper");
    assert_eq!(v["drawing"], "paper");
    assert_eq!(v["damped"], false);
    assert_eq!(v["coordinates"], serde_json::json!(["x1", "x2"]));
    // The paper's preset: c1 = 2000 N/m, as `beatlab modes paper --json` echoes it.
    let c1 = v["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "c1")
        .expect("c1");
    assert_eq!(c1["value_si"], 2000.0);
    assert_eq!(c1["unit"], "N/m");
    assert_eq!(c1["dimension"], "stiffness");
    assert_eq!(c1["scale"], "log");
    assert_eq!(
        (c1["min_si"].as_f64(), c1["max_si"].as_f64()),
        (Some(200.0), Some(20000.0))
    );
    assert_eq!(v["limits"]["max_body_bytes"], 65536);
    assert_eq!(v["limits"]["max_map_cells"], 250_000);
    let chain = Served::model_with_limits("chain", beatlab_explore::Limits::DEFAULT);
    assert_eq!(chain.get("/api/model").json()["drawing"], "chain");
    // The 100-mass chain: its closed-form lowest frequency through /api/modes.
    let (_dir, file) = crate::api_support::chain_file(100);
    let big = Served::model_with_limits(&file, beatlab_explore::Limits::DEFAULT);
    let info = big.get("/api/model").json();
    assert_eq!(info["coordinates"].as_array().unwrap().len(), 100);
    let modes = big.post("/api/modes", "{}").json();
    let w1 = 2.0 * 10.0 * (std::f64::consts::PI / 202.0).sin();
    let got = modes["modes"][0]["omega_rad_s"].as_f64().unwrap();
    assert!((got - w1).abs() <= 1e-9 * w1, "{got} vs {w1}");
}

/// `POST /api/modes` answers with the bytes `beatlab modes --json` prints.
#[test]
fn modes_is_byte_for_byte_the_cli_json() {
    let s = Served::paper();
    for (body, sets) in [
        (r#"{"set": {"c1": "2500 N/m"}}"#, vec!["c1=2500 N/m"]),
        (r#"{"set": {}}"#, vec![]),
        ("", vec![]),
        (
            r#"{"set": {"c3": 1500, "m1": "1.2 kg"}}"#,
            vec!["c3=1500", "m1=1.2 kg"],
        ),
        // Numbers reach the library as the digits sent.
        (
            r#"{"set": {"c3": 1500.3700000000001, "c2": 2.5e3}}"#,
            vec!["c3=1500.3700000000001", "c2=2.5e3"],
        ),
    ] {
        let a = s.post("/api/modes", body);
        assert_eq!(a.status, 200, "{body}: {}", a.text());
        assert_eq!(a.header("content-type"), Some("application/json"));
        let mut cli = std::process::Command::new(beatlab());
        cli.args(["modes", "paper", "--json"]);
        for set in &sets {
            cli.args(["--set", set]);
        }
        let out = cli.output().expect("beatlab modes runs");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert_eq!(
            a.text(),
            String::from_utf8(out.stdout).unwrap(),
            "{body} vs --set {sets:?}"
        );
    }
    // And the value changed with the override: f1 of c1 = 2500 N/m differs.
    let base = s.post("/api/modes", "{}").json();
    let set = s
        .post("/api/modes", r#"{"set": {"c1": "2500 N/m"}}"#)
        .json();
    assert_ne!(
        base["modes"][0]["frequency_hz"],
        set["modes"][0]["frequency_hz"]
    );
}
