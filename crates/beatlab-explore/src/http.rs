//! HTTP/1.1 on one connection: read a request (head parsed by `httparse`,
//! the parser of hyper), hand it to the router, write the [`Reply`] with
//! the [`SECURITY_HEADERS`], and keep the connection alive for the next.
//!
//! Hand-written around the parser because the bounds are the point: the
//! small synchronous servers on crates.io (tiny_http 0.12) read a header
//! line without a length bound and set no timeout on a connection, so one
//! client could grow memory without end or hold a thread forever. Here:
//! - the head is at most [`Limits::max_head_bytes`] with at most
//!   [`Limits::max_headers`] headers (431), the body at most
//!   [`Limits::max_body_bytes`] and announced by `Content-Length` (413
//!   above, refused before it is read; a chunked body: 411);
//! - a begun request must arrive within [`Limits::request_timeout`] (408),
//!   an idle kept-alive connection is closed after [`Limits::idle_timeout`];
//! - a malformed head gets 400 and the connection is closed (where the
//!   next request would start is unknown); nothing a client sends panics.

use crate::limits::Limits;
use crate::reply::{reason, Reply, SECURITY_HEADERS};
use std::io::{ErrorKind, IoSlice, Read, Write};
use std::net::TcpStream;
use std::time::{Duration, Instant};

/// The request methods the router tells apart.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Method {
    /// GET.
    Get,
    /// HEAD: as GET, without the body.
    Head,
    /// POST.
    Post,
    /// Any other (answered 405).
    Other(String),
}

/// One request, read whole.
#[derive(Debug, Clone)]
pub struct Request {
    /// The method.
    pub method: Method,
    /// The path, without the query (as sent: not percent-decoded).
    pub path: String,
    /// The query after `?`, if any.
    pub query: Option<String>,
    /// The headers, names in lower case, values as sent (non-UTF-8 values
    /// are lossily converted).
    pub headers: Vec<(String, String)>,
    /// The body (at most [`Limits::max_body_bytes`]).
    pub body: Vec<u8>,
}

impl Request {
    /// The value of header `name` (lower case); `None` when absent.
    pub fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    /// How many headers named `name` (lower case) the request has.
    pub fn header_count(&self, name: &str) -> usize {
        self.headers.iter().filter(|(n, _)| n == name).count()
    }
}

/// Serves `stream` until the client closes it, a timeout, or a refused
/// request; `handle` answers each request.
pub fn serve_connection(
    mut stream: TcpStream,
    limits: &Limits,
    handle: &dyn Fn(&Request) -> Reply,
) {
    let _ = stream.set_nodelay(true);
    let _ = stream.set_write_timeout(Some(limits.request_timeout));
    let mut buf: Vec<u8> = Vec::with_capacity(4096);
    loop {
        let (request, keep_alive) = match read_request(&mut stream, &mut buf, limits) {
            Ok(Some(r)) => r,
            Ok(None) => return,
            Err(refusal) => {
                let _ = write_reply(&mut stream, &refusal, Framing::Close, false);
                return;
            }
        };
        let reply = handle(&request);
        let framing = if keep_alive {
            Framing::KeepAlive
        } else {
            Framing::Close
        };
        let head_only = request.method == Method::Head;
        if write_reply(&mut stream, &reply, framing, head_only).is_err() || !keep_alive {
            return;
        }
    }
}

/// Whether the connection stays open after a response.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Framing {
    /// Kept alive for the next request.
    KeepAlive,
    /// Closed after this response (`Connection: close`).
    Close,
}

/// Writes `reply` with its headers and the security headers.
///
/// # Errors
/// The socket's.
pub fn write_reply(
    stream: &mut impl Write,
    reply: &Reply,
    framing: Framing,
    head_only: bool,
) -> std::io::Result<()> {
    use std::fmt::Write as _;
    let mut head = String::with_capacity(1024);
    let _ = write!(
        head,
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: {}\r\n",
        reply.status,
        reason(reply.status),
        reply.content_type,
        reply.body.len(),
        reply.caching.header()
    );
    for (name, value) in SECURITY_HEADERS {
        let _ = write!(head, "{name}: {value}\r\n");
    }
    for (name, value) in &reply.headers {
        let _ = write!(head, "{name}: {value}\r\n");
    }
    if framing == Framing::Close {
        head.push_str("Connection: close\r\n");
    }
    head.push_str("\r\n");
    let body: &[u8] = if head_only { &[] } else { &reply.body };
    // The head and the body in one writev (no copy of a large body).
    let mut parts = [IoSlice::new(head.as_bytes()), IoSlice::new(body)];
    let mut left = &mut parts[..];
    while !left.is_empty() {
        match stream.write_vectored(left) {
            Ok(0) => return Err(ErrorKind::WriteZero.into()),
            Ok(n) => IoSlice::advance_slices(&mut left, n),
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    stream.flush()
}

/// Reads the next request from `stream` (bytes already read in `buf`):
/// `Ok(None)` when the client closed or stayed idle, `Err` with the reply
/// that refuses a malformed, oversized or too slow request.
fn read_request(
    stream: &mut TcpStream,
    buf: &mut Vec<u8>,
    limits: &Limits,
) -> Result<Option<(Request, bool)>, Reply> {
    let mut deadline = (!buf.is_empty()).then(|| Instant::now() + limits.request_timeout);
    let idle_until = Instant::now() + limits.idle_timeout;
    // The head.
    let (head_len, method, target, minor, headers) = loop {
        let mut slots = vec![httparse::EMPTY_HEADER; limits.max_headers];
        let mut parsed = httparse::Request::new(&mut slots);
        match parsed.parse(buf) {
            Ok(httparse::Status::Complete(n)) => {
                let headers: Vec<(String, String)> = parsed
                    .headers
                    .iter()
                    .map(|h| {
                        (
                            h.name.to_ascii_lowercase(),
                            String::from_utf8_lossy(h.value).trim().to_string(),
                        )
                    })
                    .collect();
                break (
                    n,
                    parsed.method.unwrap_or("").to_string(),
                    parsed.path.unwrap_or("").to_string(),
                    parsed.version.unwrap_or(1),
                    headers,
                );
            }
            Ok(httparse::Status::Partial) => {
                if buf.len() > limits.max_head_bytes {
                    return Err(too_large_head(limits));
                }
            }
            Err(httparse::Error::TooManyHeaders) => {
                return Err(Reply::error(
                    431,
                    &format!("the request has more than {} headers", limits.max_headers),
                ))
            }
            Err(e) => return Err(Reply::error(400, &format!("malformed request: {e}"))),
        }
        if buf.len() > limits.max_head_bytes {
            return Err(too_large_head(limits));
        }
        let until = deadline.unwrap_or(idle_until);
        match fill(stream, buf, until) {
            Fill::Read => {
                deadline.get_or_insert_with(|| Instant::now() + limits.request_timeout);
            }
            Fill::Closed => return Ok(None),
            Fill::TimedOut if deadline.is_none() => return Ok(None),
            Fill::TimedOut => return Err(timed_out(limits)),
        }
    };
    if head_len > limits.max_head_bytes {
        return Err(too_large_head(limits));
    }
    let probe = Request {
        method: Method::Other(String::new()),
        path: String::new(),
        query: None,
        headers,
        body: Vec::new(),
    };
    if probe.header("transfer-encoding").is_some() {
        return Err(Reply::error(
            411,
            "Transfer-Encoding is not accepted: send the body with a Content-Length",
        ));
    }
    let length = match probe.header_count("content-length") {
        0 => 0,
        1 => {
            let text = probe.header("content-length").unwrap_or("");
            text.parse::<usize>().map_err(|_| {
                Reply::error(
                    400,
                    &format!("Content-Length = \"{text}\" is not a byte count"),
                )
            })?
        }
        _ => {
            return Err(Reply::error(
                400,
                "the request has more than one Content-Length",
            ))
        }
    };
    if length > limits.max_body_bytes {
        return Err(Reply::error(
            413,
            &format!(
                "the request body of {length} bytes is too large: at most {} bytes",
                limits.max_body_bytes
            ),
        ));
    }
    if length > 0
        && probe
            .header("expect")
            .is_some_and(|e| e.eq_ignore_ascii_case("100-continue"))
        && buf.len() == head_len
    {
        let _ = stream.write_all(b"HTTP/1.1 100 Continue\r\n\r\n");
    }
    let deadline = deadline.unwrap_or_else(|| Instant::now() + limits.request_timeout);
    while buf.len() < head_len + length {
        match fill(stream, buf, deadline) {
            Fill::Read => {}
            Fill::Closed => return Ok(None),
            Fill::TimedOut => return Err(timed_out(limits)),
        }
    }
    let body = buf[head_len..head_len + length].to_vec();
    buf.drain(..head_len + length);
    let (path, query) = match target.split_once('?') {
        Some((p, q)) => (p.to_string(), Some(q.to_string())),
        None => (target, None),
    };
    if !path.starts_with('/') {
        return Err(Reply::error(
            400,
            &format!("the request target \"{path}\" is not a path"),
        ));
    }
    let keep_alive = minor == 1
        && !probe
            .header("connection")
            .is_some_and(|c| c.eq_ignore_ascii_case("close"));
    let method = match method.as_str() {
        "GET" => Method::Get,
        "HEAD" => Method::Head,
        "POST" => Method::Post,
        _ => Method::Other(method),
    };
    Ok(Some((
        Request {
            method,
            path,
            query,
            headers: probe.headers,
            body,
        },
        keep_alive,
    )))
}

/// What one read brought.
enum Fill {
    /// Some bytes, appended.
    Read,
    /// The client closed the connection (or it failed).
    Closed,
    /// Nothing before the deadline.
    TimedOut,
}

/// Reads what is there into `buf`, waiting until `deadline` at most.
fn fill(stream: &mut TcpStream, buf: &mut Vec<u8>, deadline: Instant) -> Fill {
    let left = deadline.saturating_duration_since(Instant::now());
    if left.is_zero() {
        return Fill::TimedOut;
    }
    // A zero timeout would mean "block forever".
    let _ = stream.set_read_timeout(Some(left.max(Duration::from_millis(1))));
    let mut chunk = [0u8; 8192];
    match stream.read(&mut chunk) {
        Ok(0) => Fill::Closed,
        Ok(n) => {
            buf.extend_from_slice(&chunk[..n]);
            Fill::Read
        }
        Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => Fill::TimedOut,
        Err(e) if e.kind() == ErrorKind::Interrupted => Fill::Read,
        Err(_) => Fill::Closed,
    }
}

fn too_large_head(limits: &Limits) -> Reply {
    Reply::error(
        431,
        &format!(
            "the request head is too large: at most {} bytes",
            limits.max_head_bytes
        ),
    )
}

fn timed_out(limits: &Limits) -> Reply {
    Reply::error(
        408,
        &format!(
            "the request did not arrive within {} s",
            limits.request_timeout.as_secs()
        ),
    )
}
