//! The route table — every path the server answers, in one place — and the
//! embedded assets.
//!
//! | method | path | answer |
//! |---|---|---|
//! | GET | `/` | `index.html` |
//! | GET | `/assets/<file>` | a file of `src/assets/` (embedded by build.rs) |
//! | GET | `/favicon.svg`, `/favicon.ico` | the icon (`favicon.svg` of the assets; `favicon.ico` when there is one) |
//! | GET, POST | `/api/*` | [`API`] |
//!
//! HEAD is answered as GET without the body. Any other path is 404 JSON (no
//! catch-all page); a known path with another method is 405 with `Allow`.

use crate::reply::{Caching, Reply};

mod embedded {
    include!(concat!(env!("OUT_DIR"), "/assets.rs"));
}

/// An analysis or export of the API.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Api {
    /// `GET /api/model`: the model's description.
    Model,
    /// `POST /api/modes`.
    Modes,
    /// `POST /api/simulate`.
    Simulate,
    /// `POST /api/map`.
    Map,
    /// `POST /api/sweep`.
    Sweep,
    /// `POST /api/frf`.
    Frf,
    /// `POST /api/tune`.
    Tune,
    /// `POST /api/model.toml`.
    ModelToml,
    /// `POST /api/update`: several analyses of one state in one answer.
    Update,
}

/// The method a route takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verb {
    /// GET (and HEAD).
    Get,
    /// POST, with a JSON body.
    Post,
}

impl Verb {
    /// The `Allow` header's value.
    pub fn allow(self) -> &'static str {
        match self {
            Self::Get => "GET, HEAD",
            Self::Post => "POST",
        }
    }
}

/// The API's routes.
pub const API: [(&str, Verb, Api); 9] = [
    ("/api/model", Verb::Get, Api::Model),
    ("/api/modes", Verb::Post, Api::Modes),
    ("/api/simulate", Verb::Post, Api::Simulate),
    ("/api/map", Verb::Post, Api::Map),
    ("/api/sweep", Verb::Post, Api::Sweep),
    ("/api/frf", Verb::Post, Api::Frf),
    ("/api/tune", Verb::Post, Api::Tune),
    ("/api/model.toml", Verb::Post, Api::ModelToml),
    ("/api/update", Verb::Post, Api::Update),
];

/// Where a path goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Route {
    /// An embedded file, by its name in `src/assets/`.
    Asset(&'static Asset),
    /// An API route.
    Api(Api),
}

/// The route of `path` and the method it takes; `None`: 404.
pub fn route(path: &str) -> Option<(Verb, Route)> {
    if let Some((_, verb, api)) = API.iter().find(|(p, _, _)| *p == path) {
        return Some((*verb, Route::Api(*api)));
    }
    let name = match path {
        "/" => "index.html",
        "/favicon.svg" => "favicon.svg",
        "/favicon.ico" if asset("favicon.ico").is_some() => "favicon.ico",
        "/favicon.ico" => "favicon.svg",
        p => p.strip_prefix("/assets/")?,
    };
    asset(name).map(|a| (Verb::Get, Route::Asset(a)))
}

/// One embedded file.
#[derive(Debug, PartialEq, Eq)]
pub struct Asset {
    /// Its file name in `src/assets/`.
    pub name: &'static str,
    /// Its bytes.
    pub bytes: &'static [u8],
    /// Its `Content-Type`, from the extension ([`content_type`]).
    pub content_type: &'static str,
    /// Its `ETag`: a hash of the bytes, quoted.
    pub etag: String,
}

/// The embedded files, with their types and tags (made once).
pub fn assets() -> &'static [Asset] {
    static ASSETS: std::sync::OnceLock<Vec<Asset>> = std::sync::OnceLock::new();
    ASSETS.get_or_init(|| {
        embedded::ASSETS
            .iter()
            .map(|(name, bytes)| Asset {
                name,
                bytes,
                content_type: content_type(name),
                etag: etag(bytes),
            })
            .collect()
    })
}

/// The embedded file `name`, if there is one.
pub fn asset(name: &str) -> Option<&'static Asset> {
    assets().iter().find(|a| a.name == name)
}

/// The answer of an asset: 304 when `if_none_match` is its tag.
pub fn asset_reply(asset: &Asset, if_none_match: Option<&str>) -> Reply {
    let mut reply = if if_none_match.is_some_and(|t| t.split(',').any(|t| t.trim() == asset.etag)) {
        Reply {
            status: 304,
            ..Reply::ok(asset.content_type, Vec::new())
        }
    } else {
        Reply::ok(asset.content_type, asset.bytes.to_vec())
    };
    reply.caching = Caching::Revalidate;
    reply.with_header("ETag", asset.etag.clone())
}

/// The `Content-Type` of a file by its extension.
pub fn content_type(name: &str) -> &'static str {
    match name.rsplit_once('.').map_or("", |(_, e)| e) {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "svg" => "image/svg+xml",
        "ico" => "image/x-icon",
        "png" => "image/png",
        "json" => "application/json",
        "txt" | "md" => "text/plain; charset=utf-8",
        "woff2" => "font/woff2",
        _ => "application/octet-stream",
    }
}

/// A quoted 64-bit FNV-1a hash of `bytes` (an ETag; not a security token).
fn etag(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("\"{h:016x}\"")
}
