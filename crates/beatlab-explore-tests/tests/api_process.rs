//! The `beatlab explore` process: its first line of stdout is the URL (with
//! `--port 0` the chosen port), a non-loopback `--bind` prints a token and
//! requires it, and SIGINT or SIGTERM stop it with exit status 0 and the
//! port freed.

use crate::api_support::{beatlab, post_bytes, send, Spawned};
use std::time::{Duration, Instant};

/// Waits up to 10 s for the child to exit; its status.
fn wait_exit(child: &mut std::process::Child) -> std::process::ExitStatus {
    let until = Instant::now() + Duration::from_secs(10);
    loop {
        if let Some(status) = child.try_wait().expect("wait") {
            return status;
        }
        assert!(
            Instant::now() < until,
            "the server did not stop within 10 s"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn signal(child: &std::process::Child, name: &str) {
    let ok = std::process::Command::new("kill")
        .args([&format!("-{name}"), &child.id().to_string()])
        .status()
        .expect("kill runs")
        .success();
    assert!(ok, "kill -{name}");
}

#[test]
fn sigint_and_sigterm_stop_the_server_with_status_0_and_free_the_port() {
    for sig in ["INT", "TERM"] {
        let mut s = Spawned::start(&["paper"]);
        assert_eq!(s.url, format!("http://{}/", s.addr));
        // It serves, then stops on the signal.
        let a = send(
            s.addr,
            format!("GET /api/model HTTP/1.1\r\nHost: {}\r\n\r\n", s.addr).as_bytes(),
        );
        assert_eq!(a.status, 200);
        signal(&s.child, sig);
        let status = wait_exit(&mut s.child);
        assert_eq!(status.code(), Some(0), "SIG{sig}: {status:?}");
        // The port is free: it can be listened on again.
        std::net::TcpListener::bind(s.addr).expect("the port is freed");
    }
}

#[test]
fn a_model_error_is_status_2_with_the_library_message() {
    let out = std::process::Command::new(beatlab())
        .args(["explore", "papper", "--port", "0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("papper") && err.contains("paper"), "{err}");
    assert!(out.stdout.is_empty());
    let out = std::process::Command::new(beatlab())
        .args(["explore", "paper", "--set", "nope=3", "--port", "0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("nope"));
}

#[test]
fn a_bind_to_all_addresses_prints_a_token_and_requires_it() {
    let s = Spawned::start(&["paper", "--bind", "0.0.0.0"]);
    let token = s
        .url
        .split_once("/?token=")
        .map(|(_, t)| t.to_string())
        .unwrap_or_else(|| panic!("a token in {}", s.url));
    assert_eq!(token.len(), 64);
    assert!(token.bytes().all(|b| b.is_ascii_hexdigit()));
    let host = s.addr.to_string();
    let get = |path: &str, extra: &str| {
        send(
            s.addr,
            format!("GET {path} HTTP/1.1\r\nHost: {host}\r\n{extra}Connection: close\r\n\r\n")
                .as_bytes(),
        )
    };
    // Without the token, or with a wrong one: refused, naming why.
    for (path, extra) in [
        ("/", ""),
        ("/api/model", ""),
        ("/favicon.svg", ""),
        ("/?token=00", ""),
        ("/api/model", "X-Beatlab-Token: 0000\r\n"),
        (
            "/api/model",
            &format!("Cookie: beatlab_token_{}=00\r\n", s.addr.port()),
        ),
    ] {
        let a = get(path, extra);
        assert_eq!(a.status, 403, "{path} {extra}");
        assert!(a.error().contains("token"), "{path} {extra}");
    }
    let a = send(s.addr, &post_bytes(&host, "/api/modes", "{}", &[]));
    assert_eq!(a.status, 403);
    // With it: the header, or the cookie that GET /?token= sets.
    let a = get("/api/model", &format!("X-Beatlab-Token: {token}\r\n"));
    assert_eq!(a.status, 200);
    let page = get(&format!("/?token={token}"), "");
    assert_eq!(page.status, 200);
    let cookie = page.header("set-cookie").expect("the cookie").to_string();
    assert!(
        cookie.contains("HttpOnly") && cookie.contains("SameSite=Strict"),
        "{cookie}"
    );
    let pair = cookie.split(';').next().unwrap();
    assert_eq!(
        get("/api/model", &format!("Cookie: {pair}\r\n")).status,
        200
    );
    let a = send(
        s.addr,
        &post_bytes(
            &host,
            "/api/modes",
            "{}",
            &[&format!("X-Beatlab-Token: {token}")],
        ),
    );
    assert_eq!(a.status, 200);
    // A new start has a new token.
    let again = Spawned::start(&["paper", "--bind", "0.0.0.0"]);
    assert_ne!(again.url.split_once("?token=").unwrap().1, token);
}

#[test]
fn open_without_a_browser_still_serves() {
    // No xdg-open (or open) on an empty PATH: a warning, and the server serves.
    let empty = tempfile::tempdir().unwrap();
    let mut s = Spawned::start_with_path(&["paper", "--open"], empty.path().to_str());
    let a = send(
        s.addr,
        format!(
            "GET /api/model HTTP/1.1\r\nHost: {}\r\nConnection: close\r\n\r\n",
            s.addr
        )
        .as_bytes(),
    );
    assert_eq!(a.status, 200);
    signal(&s.child, "INT");
    assert_eq!(wait_exit(&mut s.child).code(), Some(0));
}
