//! A tiny static site on loopback (a `std::net` listener, one thread per
//! connection, `Connection: close`), so the harness is tested on its own:
//! pages that are clean, that log a console error, throw, reject a promise,
//! load a missing image or one from a port nothing listens on, and a
//! download.
//!
//! Every page but `/no-icon` names `/favicon.svg` as its icon. Unknown paths
//! are 404.

use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};

/// The site's base URL, `http://127.0.0.1:PORT`; it serves until the test
/// process exits.
pub fn serve() -> String {
    let listener = TcpListener::bind("127.0.0.1:0").expect("a loopback port");
    let url = format!("http://{}", listener.local_addr().unwrap());
    // A port nothing listens on: bound, then released.
    let closed = TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    std::thread::spawn(move || {
        for stream in listener.incoming().flatten() {
            std::thread::spawn(move || answer(stream, closed));
        }
    });
    url
}

const ICON: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 16 16"><circle cx="8" cy="8" r="7" fill="#36c"/></svg>"##;

/// The clean page: a range input, a button, a coloured canvas and a link
/// that downloads `hello.txt` from a blob; its script is a module, as the
/// explorer's.
const CLEAN: &str = r##"<input id="range" type="range" min="0" max="10" step="1" value="5">
<button id="button">Press</button>
<a id="download" href="#">Download</a>
<canvas id="canvas" width="400" height="200"></canvas>
<script type="module" src="/app.js"></script>"##;

const APP: &str = r##"const range = document.getElementById('range');
range.addEventListener('input', () => { document.body.dataset.value = range.value; });
document.getElementById('button').addEventListener('click', (e) => {
  document.body.dataset.clicked = `${e.isTrusted}`;
});
document.getElementById('download').addEventListener('click', (e) => {
  e.preventDefault();
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob(['hello from the page\n'], {type: 'text/plain'}));
  a.download = 'hello.txt';
  document.body.append(a);
  a.click();
  a.remove();
});
const g = document.getElementById('canvas').getContext('2d');
const grad = g.createLinearGradient(0, 0, 400, 0);
grad.addColorStop(0, '#c33'); grad.addColorStop(0.5, '#3c3'); grad.addColorStop(1, '#33c');
g.fillStyle = grad; g.fillRect(0, 0, 400, 200);
document.body.dataset.state = 'ready';
"##;

fn page(body: &str, icon: bool) -> String {
    let link = if icon {
        r##"<link rel="icon" href="/favicon.svg" type="image/svg+xml">"##
    } else {
        ""
    };
    format!(
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>fixture</title>{link}</head>\
         <body style=\"margin:0;background:#fff\">{body}</body></html>"
    )
}

fn route(path: &str, closed_port: u16) -> Option<(&'static str, String)> {
    let html = "text/html; charset=utf-8";
    Some(match path {
        "/" => (html, page(CLEAN, true)),
        "/app.js" => ("text/javascript", APP.to_string()),
        "/favicon.svg" => ("image/svg+xml", ICON.to_string()),
        "/blank" => (html, page("", true)),
        "/no-icon" => (html, page("<p>no icon</p>", false)),
        "/console-error" => (
            html,
            page("<script>console.error('boom from the page')</script>", true),
        ),
        "/exception" => (
            html,
            page(
                "<script>throw new Error('thrown by the page')</script>",
                true,
            ),
        ),
        "/rejection" => (
            html,
            page(
                "<script>Promise.reject(new Error('rejected by the page'))</script>",
                true,
            ),
        ),
        "/missing" => (html, page(r##"<img src="/missing.png" alt="">"##, true)),
        "/unreachable" => (
            html,
            page(
                &format!(r#"<img src="http://127.0.0.1:{closed_port}/x.png" alt="">"#),
                true,
            ),
        ),
        _ => return None,
    })
}

fn answer(mut stream: TcpStream, closed_port: u16) {
    let mut reader = BufReader::new(stream.try_clone().expect("a socket clones"));
    let mut request_line = String::new();
    if reader.read_line(&mut request_line).is_err() {
        return;
    }
    let mut line = String::new();
    while reader.read_line(&mut line).is_ok_and(|n| n > 2) {
        line.clear();
    }
    let path = request_line.split_whitespace().nth(1).unwrap_or("/");
    let path = path.split('?').next().unwrap_or(path);
    let (status, kind, body) = match route(path, closed_port) {
        Some((kind, body)) => ("200 OK", kind, body),
        None => ("404 Not Found", "text/plain", format!("no {path}\n")),
    };
    let _ = write!(
        stream,
        "HTTP/1.1 {status}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\n\
         Cache-Control: no-store\r\nConnection: close\r\n\r\n{body}",
        body.len()
    );
}
