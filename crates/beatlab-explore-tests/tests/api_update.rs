//! `POST /api/update` over real HTTP: each member of its answer is the
//! bytes its single route answers for the same body (`modes` byte for byte
//! `beatlab modes --json`), found where `X-Beatlab-Parts` says; a member's
//! refusal is its part, the same bytes as the single route's refusal; a
//! malformed body, an unknown or malformed member, a member's own `set` and
//! too many overrides are refused whole.

use crate::api_support::{beatlab, send, Answer, Served};
use beatlab_explore::Limits;
use serde_json::{json, Value};

/// The overrides of every request here.
const SET: &str = r#"{"c2": "2100 N/m"}"#;

/// One member per analysis, as the page asks them on a slider move (small
/// grids: the bytes, not the sizes, are the point).
fn members() -> Vec<(&'static str, Value)> {
    vec![
        ("modes", json!({})),
        (
            "simulate",
            json!({"x0": [0.01, 0], "v0": [0, 0], "duration_s": 2, "dt_s": 0.01}),
        ),
        ("sweep", json!({"param": "c3=300:30000:40", "log": true})),
        (
            "map",
            json!({"x": "c1=200:20000:20", "y": "c3=300:30000:15", "quantity": "beat-period", "log": ["x", "y"]}),
        ),
        (
            "frf",
            json!({"input": "x1", "outputs": ["x1", "x2"], "from_hz": 0.01, "to_hz": 5, "points": 120}),
        ),
        (
            "tune",
            json!({"vary": ["c3=300:30000"], "targets": ["beat-period=4s"]}),
        ),
    ]
}

/// The update's body: `set` and the members.
fn update_body(members: &[(&str, Value)]) -> String {
    let mut body = json!({ "set": serde_json::from_str::<Value>(SET).unwrap() });
    for (name, m) in members {
        body[*name] = m.clone();
    }
    body.to_string()
}

/// The single route's body of a member: the member with the update's `set`.
fn single_body(member: &Value) -> String {
    let mut body = member.clone();
    body["set"] = serde_json::from_str(SET).unwrap();
    body.to_string()
}

/// The members of an answer by `X-Beatlab-Parts`: (name, bytes).
fn parts(a: &Answer) -> Vec<(String, Vec<u8>)> {
    let header = a.header("x-beatlab-parts").expect("X-Beatlab-Parts");
    header
        .split(',')
        .map(|p| {
            let (name, place) = p.split_once('=').unwrap_or_else(|| panic!("{header}"));
            let (at, len) = place.split_once('+').unwrap_or_else(|| panic!("{header}"));
            let (at, len): (usize, usize) = (at.parse().unwrap(), len.parse().unwrap());
            // The member's key stands just before its bytes.
            let key = format!("\"{name}\":");
            assert_eq!(&a.body[at - key.len()..at], key.as_bytes(), "{header}");
            (name.to_string(), a.body[at..at + len].to_vec())
        })
        .collect()
}

#[test]
fn each_member_is_the_bytes_of_its_single_route() {
    let s = Served::paper();
    let asked = members();
    let a = s.post("/api/update", &update_body(&asked));
    assert_eq!(a.status, 200, "{}", a.text());
    assert_eq!(a.header("content-type"), Some("application/json"));
    let whole = a.json();
    let found = parts(&a);
    let names: Vec<&str> = found.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        ["modes", "simulate", "sweep", "map", "frf", "tune"],
        "the members in the documented order"
    );
    for ((name, bytes), (asked_name, member)) in found.iter().zip(&asked) {
        assert_eq!(name, asked_name);
        let single = s.post(&format!("/api/{name}"), &single_body(member));
        assert_eq!(single.status, 200, "/api/{name}: {}", single.text());
        assert!(
            *bytes == single.body,
            "{name}: the update's {} bytes are not the single route's {}",
            bytes.len(),
            single.body.len()
        );
        // The object read whole holds the same member.
        assert_eq!(
            whole[name.as_str()],
            serde_json::from_slice::<Value>(bytes).unwrap(),
            "{name}"
        );
    }
    // modes: the bytes `beatlab modes --json` prints.
    let cli = std::process::Command::new(beatlab())
        .args(["modes", "paper", "--set", "c2=2100 N/m", "--json"])
        .output()
        .unwrap();
    assert!(cli.status.success());
    assert!(found[0].1 == cli.stdout, "modes differs from the CLI's");
}

#[test]
fn a_members_refusal_is_its_part_and_the_others_answer() {
    let s = Served::paper();
    let asked = vec![
        ("modes", json!({})),
        // 600 × 600 cells: above the 250 000 of Limits::max_map_cells (400).
        (
            "map",
            json!({"x": "c1=200:20000:600", "y": "c3=300:30000:600"}),
        ),
        // No such coordinate (the library's 422).
        (
            "frf",
            json!({"input": "x9", "outputs": ["x1"], "from_hz": 0.1, "to_hz": 5, "points": 10}),
        ),
    ];
    let a = s.post("/api/update", &update_body(&asked));
    assert_eq!(a.status, 200, "{}", a.text());
    let found = parts(&a);
    for ((name, bytes), (_, member)) in found.iter().zip(&asked) {
        let single = s.post(&format!("/api/{name}"), &single_body(member));
        assert!(*bytes == single.body, "{name}: {}", single.text());
        let status = match name.as_str() {
            "modes" => 200,
            "map" => 400,
            _ => 422,
        };
        assert_eq!(single.status, status, "{name}: {}", single.text());
        if status != 200 {
            let v: Value = serde_json::from_slice(bytes).unwrap();
            assert_eq!(v["status"], status, "{v}");
        }
    }
    let map_error = serde_json::from_slice::<Value>(&found[1].1).unwrap();
    assert!(
        map_error["error"].as_str().unwrap().contains("360000"),
        "{map_error}"
    );
}

#[test]
fn malformed_updates_are_refused_whole_naming_what_is_wrong() {
    let s = Served::paper();
    let refused = |body: &str, status: u16, says: &str| {
        let a = s.post("/api/update", body);
        assert_eq!(a.status, status, "{body}: {}", a.text());
        assert!(a.header("x-beatlab-parts").is_none(), "{body}");
        let e = a.error();
        assert!(e.contains(says), "{body}: {e:?} does not say {says:?}");
    };
    refused("{\"modes\": {}", 400, "the request body");
    refused("[1, 2]", 400, "JSON object");
    refused("{}", 400, "no analysis");
    refused(
        r#"{"set": {}}"#,
        400,
        "modes, simulate, sweep, map, frf, tune",
    );
    refused(r#"{"modes": {}, "plot": {}}"#, 400, "unknown field `plot`");
    refused(r#"{"modes": []}"#, 400, "modes: ");
    refused(r#"{"simulate": {"x0": "a"}}"#, 400, "simulate: x0");
    refused(r#"{"map": {"x": "c1=1:2:3"}}"#, 400, "map: ");
    refused(
        r#"{"simulate": {"set": {"c1": "1 N/m"}}}"#,
        400,
        "simulate.set",
    );
    refused(r#"{"set": {"c9": "1 N/m"}, "modes": {}}"#, 422, "set.c9");
    let many: serde_json::Map<String, Value> = (0..=Limits::DEFAULT.max_parameters)
        .map(|i| (format!("p{i}"), json!(1)))
        .collect();
    refused(
        &json!({"set": many, "modes": {}}).to_string(),
        400,
        "at most 256",
    );
    // The bounds of every request hold: a body above 64 KiB is 413 unread,
    // no Origin is 403, GET is 405.
    let huge = format!(
        r#"{{"modes": {{}}, "tune": {{"vary": ["{}"], "targets": []}}}}"#,
        "c".repeat(70 * 1024)
    );
    assert_eq!(s.post("/api/update", &huge).status, 413);
    let no_origin = send(
        s.addr,
        format!(
            "POST /api/update HTTP/1.1\r\nHost: {}\r\nContent-Type: application/json\r\n\
             Content-Length: 13\r\nConnection: close\r\n\r\n{{\"modes\": {{}}}}",
            s.host()
        )
        .as_bytes(),
    );
    assert_eq!(no_origin.status, 403, "{}", no_origin.text());
    let get = s.get("/api/update");
    assert_eq!(get.status, 405);
    assert_eq!(get.header("allow"), Some("POST"));
    // And the server goes on serving.
    assert_eq!(s.post("/api/update", r#"{"modes": {}}"#).status, 200);
}
