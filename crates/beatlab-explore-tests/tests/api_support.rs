//! What the API tests share: a server of the library on a free loopback
//! port, in this process ([`Served`]), the `beatlab` binary ([`beatlab`]),
//! and a minimal HTTP/1.1 client over `std::net::TcpStream` ([`send`]):
//! the tests speak real HTTP on loopback, and a hostile request is just
//! bytes.

use beatlab_explore::{ExploreOptions, Limits, Server, Stopper};
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::PathBuf;
use std::time::Duration;

/// A server running on a thread of this process; stopped on drop.
pub struct Served {
    pub addr: SocketAddr,
    pub url: String,
    stopper: Stopper,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Served {
    /// The paper's model on 127.0.0.1, a free port.
    pub fn paper() -> Self {
        Self::with(ExploreOptions {
            port: 0,
            ..ExploreOptions::default()
        })
    }

    /// The server of `options`.
    pub fn with(options: ExploreOptions) -> Self {
        let server = Server::bind(&options).expect("the server binds");
        let (addr, url, stopper) = (server.addr(), server.url(), server.stopper());
        let thread = Some(std::thread::spawn(move || server.run()));
        Self {
            addr,
            url,
            stopper,
            thread,
        }
    }

    /// The model `model` with `limits`.
    pub fn model_with_limits(model: &str, limits: Limits) -> Self {
        Self::with(ExploreOptions {
            model: model.into(),
            port: 0,
            limits,
            ..ExploreOptions::default()
        })
    }

    /// The Host (and Origin authority) of this server.
    pub fn host(&self) -> String {
        self.addr.to_string()
    }

    /// `GET path` as a browser sends it (Host only).
    pub fn get(&self, path: &str) -> Answer {
        send(
            self.addr,
            format!(
                "GET {path} HTTP/1.1\r\nHost: {}\r\nConnection: close\r\n\r\n",
                self.host()
            )
            .as_bytes(),
        )
    }

    /// `POST path` with a JSON body, as the page sends it (Host, Origin).
    pub fn post(&self, path: &str, body: &str) -> Answer {
        send(self.addr, &post_bytes(&self.host(), path, body, &[]))
    }
}

impl Drop for Served {
    fn drop(&mut self) {
        self.stopper.stop();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The bytes of a POST of `body` to `path` with the page's headers and `extra`
/// header lines.
pub fn post_bytes(host: &str, path: &str, body: &str, extra: &[&str]) -> Vec<u8> {
    let mut head = format!(
        "POST {path} HTTP/1.1\r\nHost: {host}\r\nOrigin: http://{host}\r\n\
         Content-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n",
        body.len()
    );
    for e in extra {
        head.push_str(e);
        head.push_str("\r\n");
    }
    head.push_str("\r\n");
    let mut out = head.into_bytes();
    out.extend_from_slice(body.as_bytes());
    out
}

/// One response.
#[derive(Debug, Clone)]
pub struct Answer {
    pub status: u16,
    /// Names in lower case.
    pub headers: Vec<(String, String)>,
    pub body: Vec<u8>,
}

impl Answer {
    pub fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    pub fn text(&self) -> String {
        String::from_utf8(self.body.clone()).expect("a UTF-8 body")
    }

    pub fn json(&self) -> serde_json::Value {
        serde_json::from_slice(&self.body)
            .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&self.body)))
    }

    /// The `error` of a JSON error, checked to carry its status.
    pub fn error(&self) -> String {
        let v = self.json();
        assert_eq!(v["status"], self.status, "{v}");
        v["error"].as_str().expect("an error message").to_string()
    }
}

/// Sends `raw` and reads one response (the connection is closed after).
pub fn send(addr: SocketAddr, raw: &[u8]) -> Answer {
    let mut s = TcpStream::connect(addr).expect("connect");
    s.set_read_timeout(Some(Duration::from_secs(30))).unwrap();
    s.write_all(raw).expect("send");
    read_answer(&mut s)
}

/// Reads one response from `s`: the head, then Content-Length bytes.
pub fn read_answer(s: &mut TcpStream) -> Answer {
    let mut buf = Vec::new();
    let mut chunk = [0u8; 65536];
    let head_end = loop {
        if let Some(i) = buf.windows(4).position(|w| w == b"\r\n\r\n") {
            break i;
        }
        let n = s.read(&mut chunk).expect("read the head");
        assert!(
            n > 0,
            "closed before a response: {:?}",
            String::from_utf8_lossy(&buf)
        );
        buf.extend_from_slice(&chunk[..n]);
    };
    let head = String::from_utf8(buf[..head_end].to_vec()).expect("an ASCII head");
    let mut lines = head.split("\r\n");
    let status: u16 = lines
        .next()
        .and_then(|l| l.split(' ').nth(1))
        .and_then(|c| c.parse().ok())
        .expect("a status line");
    let headers: Vec<(String, String)> = lines
        .filter_map(|l| l.split_once(':'))
        .map(|(n, v)| (n.trim().to_ascii_lowercase(), v.trim().to_string()))
        .collect();
    let length: usize = headers
        .iter()
        .find(|(n, _)| n == "content-length")
        .map(|(_, v)| v.parse().expect("a length"))
        .expect("a Content-Length");
    let mut body = buf[head_end + 4..].to_vec();
    while body.len() < length {
        let n = s.read(&mut chunk).expect("read the body");
        assert!(n > 0, "closed in the body");
        body.extend_from_slice(&chunk[..n]);
    }
    body.truncate(length);
    Answer {
        status,
        headers,
        body,
    }
}

/// The `beatlab` binary of this build: `$BEATLAB_BIN`, or the one beside
/// this test binary's folder (`target/<profile>/beatlab`, built by `cargo
/// test --workspace` or `cargo build -p beatlab-cli`).
pub fn beatlab() -> PathBuf {
    if let Some(p) = std::env::var_os("BEATLAB_BIN") {
        return p.into();
    }
    let exe = std::env::current_exe().expect("the test binary's path");
    let profile = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("target/<profile>");
    let bin = profile.join(format!("beatlab{}", std::env::consts::EXE_SUFFIX));
    assert!(
        bin.exists(),
        "{} is missing: build it (cargo build --release -p beatlab-cli) or set BEATLAB_BIN",
        bin.display()
    );
    bin
}

/// `beatlab explore ARGS --port 0` started, with the URL of its first line.
pub struct Spawned {
    pub child: std::process::Child,
    pub url: String,
    pub addr: SocketAddr,
}

impl Spawned {
    pub fn start(args: &[&str]) -> Self {
        Self::start_with_path(args, None)
    }

    /// As [`Spawned::start`], with `PATH` replaced by `path` when given.
    pub fn start_with_path(args: &[&str], path: Option<&str>) -> Self {
        use std::io::BufRead;
        let mut command = std::process::Command::new(beatlab());
        if let Some(p) = path {
            command.env("PATH", p);
        }
        let mut child = command
            .arg("explore")
            .args(args)
            .args(["--port", "0"])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .expect("beatlab explore starts");
        let mut line = String::new();
        std::io::BufReader::new(child.stdout.take().expect("stdout"))
            .read_line(&mut line)
            .expect("the URL line");
        let url = line.trim().to_string();
        let authority = url
            .strip_prefix("http://")
            .and_then(|r| r.split('/').next())
            .unwrap_or_else(|| panic!("a URL on the first line: {url:?}"));
        let addr = authority.parse().expect("ADDR:PORT");
        Self { child, url, addr }
    }
}

impl Drop for Spawned {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The TOML of a fixed–fixed chain of `n` masses m = 1 kg and n + 1
/// springs k = 100 N/m (models/chain.toml with n masses): ω_j =
/// 2·√(k/m)·sin(jπ/(2(n + 1))).
pub fn chain_toml(n: usize) -> String {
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

/// [`chain_toml`] written to a file of a fresh temporary folder (kept
/// while the returned folder lives).
pub fn chain_file(n: usize) -> (tempfile::TempDir, String) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(format!("chain{n}.toml"));
    std::fs::write(&path, chain_toml(n)).unwrap();
    let path = path.to_string_lossy().into_owned();
    (dir, path)
}
