//! One page (a tab) of a [`Chromium`], driven over the DevTools protocol:
//! commands with a deadline, every event kept, and what the tests ask of a
//! page — navigate, evaluate, wait for a condition, screenshot, downloads,
//! and the list of [`Page::problems`].
//!
//! The mouse and keyboard are in [`super::input`].

use std::collections::HashMap;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use base64::Engine as _;
use serde_json::{json, Value};

use super::chromium::{Chromium, WINDOW};

/// The longest any one command may take (generous: the machine is shared
/// and a page may be busy).
pub const COMMAND_TIMEOUT: Duration = Duration::from_secs(30);

/// A page attached over a flat session, with its own download directory.
pub struct Page {
    browser: Chromium,
    session: String,
    next_id: u64,
    /// Every event received, in order (browser-level ones too).
    events: Vec<Value>,
    downloads: PathBuf,
    timeout: Duration,
}

/// A finished download: the name the page gave it and where it is.
pub struct Download {
    pub suggested_name: String,
    pub path: PathBuf,
}

impl Page {
    /// The CPU time the browser's processes have used, ms, by kind.
    pub fn browser_cpu_ms(&self) -> std::collections::BTreeMap<String, f64> {
        self.browser.cpu_ms()
    }

    /// Opens a page in `browser`: a new target attached with a flat session,
    /// the Page, Runtime, Log and Network domains enabled, the viewport set to
    /// [`WINDOW`] and downloads allowed into a directory of the profile.
    ///
    /// # Errors
    /// The first command that failed or timed out.
    pub fn open(browser: Chromium) -> Result<Self, String> {
        let downloads = browser.profile().join("downloads");
        std::fs::create_dir_all(&downloads).map_err(|e| e.to_string())?;
        let mut page = Self {
            browser,
            session: String::new(),
            next_id: 0,
            events: Vec::new(),
            downloads,
            timeout: COMMAND_TIMEOUT,
        };
        let target = page.browser_call("Target.createTarget", json!({"url": "about:blank"}))?;
        let target = target["targetId"]
            .as_str()
            .ok_or("no targetId")?
            .to_string();
        let attached = page.browser_call(
            "Target.attachToTarget",
            json!({"targetId": target, "flatten": true}),
        )?;
        page.session = attached["sessionId"]
            .as_str()
            .ok_or("no sessionId")?
            .to_string();
        let downloads = page.downloads.display().to_string();
        page.browser_call(
            "Browser.setDownloadBehavior",
            json!({"behavior": "allowAndName", "downloadPath": downloads, "eventsEnabled": true}),
        )?;
        for domain in ["Page", "Runtime", "Log", "Network"] {
            page.call(&format!("{domain}.enable"), json!({}))?;
        }
        page.call(
            "Emulation.setDeviceMetricsOverride",
            json!({"width": WINDOW.0, "height": WINDOW.1, "deviceScaleFactor": 1, "mobile": false}),
        )?;
        Ok(page)
    }

    /// Sets how long a command may take from now on (default
    /// [`COMMAND_TIMEOUT`]).
    pub fn set_command_timeout(&mut self, timeout: Duration) {
        self.timeout = timeout;
    }

    /// A command to the page's session.
    ///
    /// # Errors
    /// The protocol's error, or a timeout (see [`Page::set_command_timeout`]).
    pub fn call(&mut self, method: &str, params: Value) -> Result<Value, String> {
        let session = self.session.clone();
        self.command(method, params, Some(&session))
    }

    /// A command to the browser itself (no session).
    ///
    /// # Errors
    /// As [`Page::call`].
    pub fn browser_call(&mut self, method: &str, params: Value) -> Result<Value, String> {
        self.command(method, params, None)
    }

    fn command(
        &mut self,
        method: &str,
        params: Value,
        session: Option<&str>,
    ) -> Result<Value, String> {
        self.next_id += 1;
        let id = self.next_id;
        let mut message = json!({"id": id, "method": method, "params": params});
        if let Some(session) = session {
            message["sessionId"] = json!(session);
        }
        self.browser
            .send(&message)
            .map_err(|e| format!("{method}: cannot write to the browser: {e}"))?;
        let deadline = Instant::now() + self.timeout;
        loop {
            let reply = self
                .browser
                .receive(deadline)
                .map_err(|e| format!("{method}: {e}"))?;
            if reply["id"].as_u64() == Some(id) {
                return match reply.get("error") {
                    Some(error) => Err(format!("{method}: {error}")),
                    None => Ok(reply["result"].clone()),
                };
            }
            if reply.get("method").is_some() {
                self.events.push(reply);
            }
        }
    }

    /// Moves the events that have arrived into [`Page::events`], waiting
    /// until `deadline` for at least one when `deadline` is given.
    pub(super) fn pump(&mut self, deadline: Option<Instant>) {
        if let Some(deadline) = deadline {
            if let Ok(event) = self.browser.receive(deadline) {
                if event.get("method").is_some() {
                    self.events.push(event);
                }
            }
        }
        while let Some(event) = self.browser.try_receive() {
            if event.get("method").is_some() {
                self.events.push(event);
            }
        }
    }

    /// Every event so far.
    pub fn events(&mut self) -> &[Value] {
        self.pump(None);
        &self.events
    }

    /// Waits for an event, after the first `from` events, for which `matches`
    /// holds, and returns its index.
    ///
    /// # Errors
    /// "timed out" after `timeout`, naming `what`.
    pub fn wait_event(
        &mut self,
        from: usize,
        timeout: Duration,
        what: &str,
        matches: impl Fn(&Value) -> bool,
    ) -> Result<usize, String> {
        let deadline = Instant::now() + timeout;
        let mut seen = from;
        loop {
            if let Some(i) = self.events[seen..].iter().position(&matches) {
                return Ok(seen + i);
            }
            seen = self.events.len();
            if Instant::now() >= deadline {
                return Err(format!("timed out after {timeout:?} waiting for {what}"));
            }
            self.pump(Some(deadline));
        }
    }

    /// Navigates to `url` and waits for its load event.
    ///
    /// # Errors
    /// A navigation error (`net::ERR_…`) or a timeout.
    pub fn goto(&mut self, url: &str, timeout: Duration) -> Result<(), String> {
        let from = self.events().len();
        let result = self.call("Page.navigate", json!({"url": url}))?;
        if let Some(error) = result.get("errorText") {
            return Err(format!("navigating to {url}: {error}"));
        }
        self.wait_event(from, timeout, &format!("the load event of {url}"), |e| {
            e["method"] == "Page.loadEventFired"
        })
        .map(|_| ())
    }

    /// Evaluates `expression` in the page (a promise is awaited) and returns
    /// its value (`null` for `undefined`).
    ///
    /// # Errors
    /// The exception the expression threw, or a timeout.
    pub fn eval(&mut self, expression: &str) -> Result<Value, String> {
        let result = self.call(
            "Runtime.evaluate",
            json!({"expression": expression, "awaitPromise": true, "returnByValue": true,
                   "userGesture": true}),
        )?;
        if let Some(details) = result.get("exceptionDetails") {
            let text = details["exception"]["description"]
                .as_str()
                .or(details["text"].as_str())
                .unwrap_or("an exception");
            return Err(format!("{expression}: {text}"));
        }
        Ok(result["result"]
            .get("value")
            .cloned()
            .unwrap_or(Value::Null))
    }

    /// Polls `expression` every 20 ms until its value is truthy (not
    /// `null`, `false`, `0` or `""`) and returns that value.
    ///
    /// # Errors
    /// After `timeout`: what was awaited, the last value and the page's
    /// problems so far; or the exception the expression threw.
    pub fn wait_until(
        &mut self,
        expression: &str,
        timeout: Duration,
        what: &str,
    ) -> Result<Value, String> {
        let deadline = Instant::now() + timeout;
        loop {
            let value = self.eval(expression)?;
            let truthy = match &value {
                Value::Null | Value::Bool(false) => false,
                Value::Number(n) => n.as_f64() != Some(0.0),
                Value::String(s) => !s.is_empty(),
                _ => true,
            };
            if truthy {
                return Ok(value);
            }
            if Instant::now() >= deadline {
                return Err(format!(
                    "timed out after {timeout:?} waiting for {what} ({expression} = {value}); \
                     problems so far: {:?}",
                    self.problems()
                ));
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// The value of attribute `name` of the first element matching
    /// `selector` (`null` when either is absent).
    ///
    /// # Errors
    /// When the evaluation fails.
    pub fn attribute(&mut self, selector: &str, name: &str) -> Result<Value, String> {
        self.eval(&format!(
            "document.querySelector({})?.getAttribute({}) ?? null",
            json!(selector),
            json!(name)
        ))
    }

    /// A PNG of the viewport.
    ///
    /// # Errors
    /// When the command fails or its data is not base64.
    pub fn screenshot(&mut self) -> Result<Vec<u8>, String> {
        let shot = self.call("Page.captureScreenshot", json!({"format": "png"}))?;
        let data = shot["data"].as_str().ok_or("no screenshot data")?;
        base64::engine::general_purpose::STANDARD
            .decode(data)
            .map_err(|e| e.to_string())
    }

    /// The downloads begun after the first `from` events (see
    /// [`Page::events`]) once all have completed; waits for `count`.
    ///
    /// # Errors
    /// A cancelled download, or fewer than `count` complete within `timeout`.
    pub fn downloads(
        &mut self,
        from: usize,
        count: usize,
        timeout: Duration,
    ) -> Result<Vec<Download>, String> {
        let deadline = Instant::now() + timeout;
        loop {
            self.pump(None);
            let mut names = HashMap::new();
            let mut done = Vec::new();
            for event in &self.events[from..] {
                let params = &event["params"];
                let guid = params["guid"].as_str().unwrap_or_default().to_string();
                match event["method"].as_str() {
                    Some("Browser.downloadWillBegin") => {
                        let name = params["suggestedFilename"].as_str().unwrap_or_default();
                        names.insert(guid, name.to_string());
                    }
                    Some("Browser.downloadProgress") => match params["state"].as_str() {
                        Some("completed") => done.push(guid),
                        Some("canceled") => return Err(format!("download {guid} was cancelled")),
                        _ => {}
                    },
                    _ => {}
                }
            }
            if done.len() >= count {
                return Ok(done
                    .into_iter()
                    .map(|guid| Download {
                        suggested_name: names.get(&guid).cloned().unwrap_or_default(),
                        path: self.downloads.join(&guid),
                    })
                    .collect());
            }
            if Instant::now() >= deadline {
                return Err(format!(
                    "{} of {count} downloads completed within {timeout:?} (begun: {names:?})",
                    done.len()
                ));
            }
            self.pump(Some(
                deadline.min(Instant::now() + Duration::from_millis(50)),
            ));
        }
    }

    /// The requests the page sent after the first `from` events: (method,
    /// URL, body), in order.
    pub fn requests(&mut self, from: usize) -> Vec<(String, String, Option<String>)> {
        self.pump(None);
        self.events[from..]
            .iter()
            .filter(|e| e["method"] == "Network.requestWillBeSent")
            .map(|e| {
                let request = &e["params"]["request"];
                (
                    request["method"].as_str().unwrap_or_default().to_string(),
                    request["url"].as_str().unwrap_or_default().to_string(),
                    request["postData"].as_str().map(str::to_string),
                )
            })
            .collect()
    }
}
