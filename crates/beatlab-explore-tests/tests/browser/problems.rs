//! What a clean page leaves empty, read from the events a [`Page`] kept:
//! console errors and assertions (`Runtime.consoleAPICalled`), uncaught
//! exceptions and rejections (`Runtime.exceptionThrown`), browser log errors
//! such as CSP violations (`Log.entryAdded`), failed requests
//! (`Network.loadingFailed`, except those the page cancelled: aborting a
//! stale request is the page coalescing a drag) and responses with status
//! ≥ 400 (`Network.responseReceived`).
//!
//! Headless Chromium does not fetch a page's icon itself, so
//! [`Page::icon_problems`] fetches every icon the page names, and
//! `/favicon.ico`, from the page.

use std::collections::HashMap;

use serde_json::Value;

use super::cdp::Page;

impl Page {
    /// What a clean page leaves empty: console errors and assertions,
    /// uncaught exceptions, browser log errors, failed requests (not those
    /// the page cancelled) and responses with status ≥ 400, each as a line
    /// naming the message or the URL.
    pub fn problems(&mut self) -> Vec<String> {
        self.problems_since(0)
    }

    /// [`Page::problems`] among the events after the first `from` (see
    /// [`Page::events`]).
    pub fn problems_since(&mut self, from: usize) -> Vec<String> {
        let mut urls = HashMap::new();
        let mut problems = Vec::new();
        for event in &self.events()[from..] {
            let params = &event["params"];
            match event["method"].as_str().unwrap_or_default() {
                "Network.requestWillBeSent" => {
                    urls.insert(
                        params["requestId"].to_string(),
                        params["request"]["url"]
                            .as_str()
                            .unwrap_or_default()
                            .to_string(),
                    );
                }
                "Runtime.consoleAPICalled" => {
                    let kind = params["type"].as_str().unwrap_or_default();
                    if kind == "error" || kind == "assert" {
                        let args: Vec<String> = params["args"]
                            .as_array()
                            .into_iter()
                            .flatten()
                            .map(|a| match a.get("value") {
                                Some(Value::String(s)) => s.clone(),
                                Some(v) => v.to_string(),
                                None => a["description"].as_str().unwrap_or("?").to_string(),
                            })
                            .collect();
                        problems.push(format!("console.{kind}: {}", args.join(" ")));
                    }
                }
                "Runtime.exceptionThrown" => {
                    let details = &params["exceptionDetails"];
                    let text = details["exception"]["description"]
                        .as_str()
                        .or(details["text"].as_str())
                        .unwrap_or("?");
                    problems.push(format!("uncaught: {text}"));
                }
                "Log.entryAdded" if params["entry"]["level"] == "error" => {
                    let entry = &params["entry"];
                    problems.push(format!(
                        "log: {} ({})",
                        entry["text"].as_str().unwrap_or("?"),
                        entry["url"].as_str().unwrap_or("")
                    ));
                }
                "Network.loadingFailed" if params["canceled"] != true => {
                    let url = urls.get(&params["requestId"].to_string());
                    problems.push(format!(
                        "request failed: {}: {}",
                        url.map_or("?", String::as_str),
                        params["errorText"].as_str().unwrap_or("?")
                    ));
                }
                "Network.responseReceived" => {
                    let status = params["response"]["status"].as_f64().unwrap_or(0.0);
                    if status >= 400.0 {
                        problems.push(format!(
                            "HTTP {status}: {}",
                            params["response"]["url"].as_str().unwrap_or("?")
                        ));
                    }
                }
                _ => {}
            }
        }
        problems
    }

    /// Fetches, from the page, each `link[rel~=icon]` it names and
    /// `/favicon.ico`; returns one line per icon that is not a 200 response
    /// with an `image/` content type.
    ///
    /// # Errors
    /// When the evaluation fails.
    pub fn icon_problems(&mut self) -> Result<Vec<String>, String> {
        let found = self.eval(
            "Promise.all([...document.querySelectorAll('link[rel~=icon]')].map(l => l.href)\
               .concat([new URL('/favicon.ico', location.href).href])\
               .map(url => fetch(url).then(r => [url, r.status, r.headers.get('content-type')],\
                                           e => [url, 0, String(e)])))",
        )?;
        Ok(found
            .as_array()
            .into_iter()
            .flatten()
            .filter(|icon| {
                icon[1] != 200 || !icon[2].as_str().is_some_and(|t| t.starts_with("image/"))
            })
            .map(|icon| {
                let url = icon[0].as_str().unwrap_or("?");
                let kind = icon[2].as_str().unwrap_or("none");
                format!("icon {url}: status {}, type {kind}", icon[1])
            })
            .collect())
    }
}
