//! Hostile and malformed requests: each gets a 4xx JSON error naming what
//! was wrong, and the server keeps serving (every test ends with a good
//! request answered).

use crate::api_support::{post_bytes, read_answer, send, Served};
use beatlab_explore::Limits;
use std::io::Write;
use std::net::TcpStream;
use std::time::{Duration, Instant};

/// The server still answers a good request.
fn still_serves(s: &Served) {
    let a = s.post("/api/modes", r#"{"set": {"c1": "2500 N/m"}}"#);
    assert_eq!(a.status, 200, "{}", a.text());
}

#[test]
fn bad_bodies_are_400_or_422_naming_the_field_and_value() {
    let s = Served::paper();
    for (body, status, names) in [
        ("{", 400, vec!["request body"]),
        ("[1, 2]", 400, vec!["request body"]),
        (
            r#"{"set": {"c1": "2500 N/m"}} trailing"#,
            400,
            vec!["trailing"],
        ),
        (
            r#"{"set": {"c1": true}}"#,
            400,
            vec!["set.c1", "true", "quantity"],
        ),
        (r#"{"set": ["c1"]}"#, 400, vec!["set"]),
        (r#"{"sett": {}}"#, 400, vec!["sett"]),
        (r#"{"set": {"c9": "1 N/m"}}"#, 422, vec!["set.c9", "c9"]),
        (r#"{"set": {"c1": "2500 kg"}}"#, 422, vec!["set.c1", "kg"]),
        (r#"{"set": {"c1": "lots"}}"#, 422, vec!["set.c1", "lots"]),
    ] {
        let a = s.post("/api/modes", body);
        assert_eq!(a.status, status, "{body}: {}", a.text());
        assert_eq!(a.header("content-type"), Some("application/json"));
        let e = a.error();
        for n in names {
            assert!(e.contains(n), "{body}: {e:?} should name {n:?}");
        }
    }
    still_serves(&s);
}

#[test]
fn too_many_parameters_and_a_huge_body_are_refused_before_any_work() {
    let s = Served::paper();
    let set: Vec<String> = (0..300).map(|i| format!("\"p{i}\": 1")).collect();
    let a = s.post("/api/modes", &format!("{{\"set\": {{{}}}}}", set.join(",")));
    assert_eq!(a.status, 400);
    assert!(a.error().contains("at most 256"), "{}", a.text());
    // 1 MiB announced: refused from the head, the body never read.
    let head = format!(
        "POST /api/modes HTTP/1.1\r\nHost: {h}\r\nOrigin: http://{h}\r\n\
         Content-Type: application/json\r\nContent-Length: 1048576\r\n\r\n",
        h = s.host()
    );
    let a = send(s.addr, head.as_bytes());
    assert_eq!(a.status, 413);
    assert!(a.error().contains("65536"), "{}", a.text());
    // A chunked body (no length) is refused too.
    let head = format!(
        "POST /api/modes HTTP/1.1\r\nHost: {h}\r\nOrigin: http://{h}\r\n\
         Content-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n2\r\n{{}}\r\n0\r\n\r\n",
        h = s.host()
    );
    assert_eq!(send(s.addr, head.as_bytes()).status, 411);
    // A head of more than 16 KiB: 431.
    let big = format!(
        "GET / HTTP/1.1\r\nHost: {}\r\nX-Junk: {}\r\n\r\n",
        s.host(),
        "a".repeat(20_000)
    );
    assert_eq!(send(s.addr, big.as_bytes()).status, 431);
    // Not HTTP at all: 400.
    assert_eq!(send(s.addr, b"\x16\x03\x01 hello\r\n\r\n").status, 400);
    // A body that is not JSON by its type: 415.
    let raw = String::from_utf8(post_bytes(&s.host(), "/api/modes", "{}", &[]))
        .unwrap()
        .replace("application/json", "text/plain");
    let a = send(s.addr, raw.as_bytes());
    assert_eq!(a.status, 415);
    still_serves(&s);
}

#[test]
fn a_wrong_host_a_foreign_origin_and_origin_null_are_refused() {
    let s = Served::paper();
    let h = s.host();
    let port = s.addr.port();
    for (raw, what) in [
        (
            format!("GET / HTTP/1.1\r\nHost: evil.example:{port}\r\n\r\n"),
            "evil.example",
        ),
        (
            "GET /api/model HTTP/1.1\r\nHost: 127.0.0.1:1\r\n\r\n".to_string(),
            "127.0.0.1:1",
        ),
        ("GET / HTTP/1.1\r\n\r\n".to_string(), "no Host"),
        (
            format!("GET /api/model HTTP/1.1\r\nHost: {h}\r\nOrigin: http://evil.example\r\n\r\n"),
            "evil.example",
        ),
        (
            format!("GET /api/model HTTP/1.1\r\nHost: {h}\r\nSec-Fetch-Site: cross-site\r\n\r\n"),
            "cross-site",
        ),
    ] {
        let a = send(s.addr, raw.as_bytes());
        assert_eq!(a.status, 403, "{raw}");
        assert!(a.error().contains(what), "{raw}: {}", a.text());
    }
    for extra in [vec!["Origin: null"], vec![]] {
        // post_bytes sends the right Origin first; a second one (or a POST
        // without any) is built by hand.
        let raw = if extra.is_empty() {
            format!(
                "POST /api/modes HTTP/1.1\r\nHost: {h}\r\nContent-Type: application/json\r\n\
                 Content-Length: 2\r\n\r\n{{}}"
            )
        } else {
            format!(
                "POST /api/modes HTTP/1.1\r\nHost: {h}\r\nOrigin: null\r\n\
                 Content-Type: application/json\r\nContent-Length: 2\r\n\r\n{{}}"
            )
        };
        let a = send(s.addr, raw.as_bytes());
        assert_eq!(a.status, 403, "{raw}");
        assert!(a.error().contains("Origin"), "{}", a.text());
    }
    // localhost names this server too.
    let a = send(
        s.addr,
        &post_bytes(&format!("localhost:{port}"), "/api/modes", "{}", &[]),
    );
    assert_eq!(a.status, 200);
    still_serves(&s);
}

#[test]
fn two_hundred_concurrent_clients_are_all_answered() {
    let s = Served::paper();
    let (addr, host) = (s.addr, s.host());
    let threads: Vec<_> = (0..200)
        .map(|i| {
            let host = host.clone();
            std::thread::spawn(move || {
                let body = format!(r#"{{"set": {{"c1": "{} N/m"}}}}"#, 1000 + i);
                send(addr, &post_bytes(&host, "/api/modes", &body, &[])).status
            })
        })
        .collect();
    let statuses: Vec<u16> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    // Every one answered: 200, or 503 when the analyses were busy too long.
    assert!(
        statuses.iter().all(|s| *s == 200 || *s == 503),
        "{statuses:?}"
    );
    assert!(
        statuses.iter().filter(|s| **s == 200).count() >= 100,
        "{statuses:?}"
    );
    still_serves(&s);
}

#[test]
fn a_slow_partial_request_blocks_no_one_and_is_dropped_at_its_deadline() {
    let limits = Limits {
        request_timeout: Duration::from_millis(500),
        ..Limits::DEFAULT
    };
    let s = Served::model_with_limits("paper", limits);
    // Slowloris: half a head, then nothing.
    let mut slow = TcpStream::connect(s.addr).unwrap();
    slow.write_all(format!("POST /api/modes HTTP/1.1\r\nHost: {}\r\n", s.host()).as_bytes())
        .unwrap();
    let begun = Instant::now();
    still_serves(&s);
    assert!(
        begun.elapsed() < Duration::from_millis(400),
        "{:?}",
        begun.elapsed()
    );
    // At the deadline the slow one gets 408 and is closed.
    slow.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
    let a = read_answer(&mut slow);
    assert_eq!(a.status, 408);
    still_serves(&s);
}

#[test]
fn busy_analyses_answer_503_not_a_crash() {
    // No analysis may run: every API request waits its bound, then 503.
    let limits = Limits {
        max_analyses: 0,
        analysis_wait: Duration::from_millis(50),
        ..Limits::DEFAULT
    };
    let s = Served::model_with_limits("paper", limits);
    let a = s.post("/api/modes", "{}");
    assert_eq!(a.status, 503);
    assert_eq!(a.header("retry-after"), Some("1"));
    assert!(a.error().contains("busy"));
    // The page itself is no analysis.
    assert_eq!(s.get("/").status, 200);
}
