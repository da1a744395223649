//! The explorer in a real browser, on the paper's model: the page loads
//! clean, its f1 is the library's (byte for byte the text of `beatlab modes
//! --json`, before and after a slider moves), a click on the map moves the
//! point and the parameters follow, the animation advances, and the
//! latencies of a slider move (50 moves: median and p95, held to what was
//! reached with a margin) and a 200 × 200 map are measured (printed).

use std::time::Duration;

use crate::browser::cdp::Page;
use crate::browser::explorer::{self, last_set, page_f1};
use crate::browser::notice;

/// A sanity bound on one update's latency, far above the targets (16 ms for
/// a slider move, 100 ms for a 200 × 200 map): only a hang or a pathology
/// fails it on a loaded machine.
const SANE_LATENCY_MS: f64 = 20_000.0;

/// The times of one update, from its input event (the page's own marks).
#[derive(Debug, Clone, Copy)]
struct Timing {
    /// `body[data-answer-ms]`: until the answer is read and parsed (compute
    /// and transfer).
    answer_ms: f64,
    /// `body[data-latency-ms]`: until the last figure on screen is drawn.
    drawn_ms: f64,
}

/// The [`Timing`] of the update that `act` starts, once the page is ready
/// again.
fn latency_ms(page: &mut Page, test: &str, act: impl FnOnce(&mut Page)) -> Timing {
    page.eval("delete document.body.dataset.latencyMs; delete document.body.dataset.answerMs")
        .unwrap();
    act(page);
    page.wait_until(
        "document.body.dataset.state === 'ready' && document.body.dataset.latencyMs",
        explorer::READY,
        "the update's latency",
    )
    .unwrap_or_else(|e| panic!("{test}: {e}"));
    let read = |page: &mut Page, name: &str| -> f64 {
        let ms = page.attribute("body", name).unwrap();
        ms.as_str()
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("{test}: {name} = {ms}"))
    };
    Timing {
        answer_ms: read(page, "data-answer-ms"),
        drawn_ms: read(page, "data-latency-ms"),
    }
}

/// Picks `side` cells per axis in the map's chooser.
/// (The map is on screen, as it is for whoever picks in its toolbar: the
/// page asks only what the figures on screen show.)
fn map_side(page: &mut Page, side: u32) {
    page.eval(&format!(
        "(() => {{ const s = document.querySelector('select[data-state-key=mn]'); \
         s.value = '{side}'; s.dispatchEvent(new Event('change')); }})()"
    ))
    .unwrap();
}

fn median(mut values: Vec<f64>) -> (f64, Vec<f64>) {
    values.sort_by(f64::total_cmp);
    (values[values.len() / 2], values)
}

#[test]
fn the_page_loads_clean_and_its_f1_is_the_librarys() {
    let Some((_server, mut page)) = explorer::open("explore load", &["paper"]) else {
        return;
    };
    assert_eq!(
        page.problems(),
        Vec::<String>::new(),
        "the page's first load"
    );
    assert_eq!(page.icon_problems().unwrap(), Vec::<String>::new());
    let cli = explorer::f1_text(&explorer::modes_json("paper", &[]));
    assert_eq!(page_f1(&mut page), cli, "f1 of the paper's model");
    // Every figure drew something.
    for figure in [
        "animation",
        "history",
        "energy",
        "spectrum",
        "map",
        "sweep",
        "tune",
    ] {
        let drawn = page
            .eval(&format!(
                "document.querySelectorAll('#{figure} svg').length"
            ))
            .unwrap();
        assert!(drawn.as_u64() >= Some(1), "#{figure} has no drawing");
    }
    // The energy figure shows the exchange between the coordinates (the
    // API's E_i), and the sweep its f1 and f2 from the columns layout.
    for (figure, says) in [
        ("energy", "Energy exchange between coordinates"),
        ("energy", "E(x1)"),
        ("energy", "E(x2)"),
        ("sweep", "f2"),
    ] {
        let text = page
            .eval(&format!("document.querySelector('#{figure}').textContent"))
            .unwrap();
        assert!(
            text.as_str().is_some_and(|t| t.contains(says)),
            "#{figure} lacks {says:?}: {text}"
        );
    }
}

#[test]
fn a_slider_moves_f1_to_the_librarys_value() {
    let Some((_server, mut page)) = explorer::open("explore slider", &["paper"]) else {
        return;
    };
    let before = page_f1(&mut page);
    let from = page.events().len();
    page.focus("input[type=range][data-param=c1]").unwrap();
    for _ in 0..5 {
        page.press("ArrowRight").unwrap();
    }
    let after = explorer::wait_f1_change(&mut page, "explore slider", &before);
    let set = last_set(&mut page, from, "/api/update");
    assert!(
        set.iter().any(|(name, _)| name == "c1"),
        "the page sent {set:?}"
    );
    let field = page
        .eval("document.querySelector('input[data-param-value=c1]').value")
        .unwrap();
    let c1 = &set.iter().find(|(n, _)| n == "c1").unwrap().1;
    assert!(
        c1.starts_with(field.as_str().unwrap()),
        "the field shows {field}, the page sent c1 = {c1}"
    );
    assert_eq!(
        after,
        explorer::f1_text(&explorer::modes_json("paper", &set)),
        "f1 after c1 = {c1}"
    );
    // A stiffer spring never lowers a natural frequency (Rayleigh).
    let (before, after): (f64, f64) = (before.parse().unwrap(), after.parse().unwrap());
    assert!(
        after > before,
        "f1 went from {before} to {after} as c1 rose"
    );
    assert_eq!(
        explorer::problems_but_unbuilt(&mut page),
        Vec::<String>::new()
    );
}

#[test]
fn a_click_on_the_map_moves_the_point_and_the_parameters_follow() {
    let Some((_server, mut page)) = explorer::open("explore map", &["paper"]) else {
        return;
    };
    let before = page.attribute("#map", "data-point").unwrap();
    let axes = last_set_axes(&mut page);
    let from = page.events().len();
    // Inside the axes' frame, away from the current point.
    page.click_in("#map svg rect[fill=none]", 0.2, 0.7).unwrap();
    page.wait_until(
        &format!("document.body.dataset.state === 'ready' && document.querySelector('#map').dataset.point !== {}", before),
        explorer::READY,
        "the map's point to move",
    )
    .unwrap();
    let point = page.attribute("#map", "data-point").unwrap();
    let xy: Vec<f64> = point
        .as_str()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(xy.len(), 2, "data-point = {point}");
    // The fields show the point (6 significant digits; the paper's
    // stiffnesses are shown in N/m, their SI unit).
    for (name, value) in [&axes.0, &axes.1].into_iter().zip(&xy) {
        let field = page
            .eval(&format!(
                "Number(document.querySelector('input[data-param-value={name}]').value)"
            ))
            .unwrap();
        let field = field.as_f64().unwrap();
        assert!(
            (field - value).abs() <= 1e-5 * value.abs(),
            "{name}: field {field}, point {value}"
        );
    }
    let set = last_set(&mut page, from, "/api/update");
    for name in [&axes.0, &axes.1] {
        assert!(
            set.iter().any(|(n, _)| n == name),
            "{name} not sent: {set:?}"
        );
    }
    assert_eq!(
        page_f1(&mut page),
        explorer::f1_text(&explorer::modes_json("paper", &set))
    );
    assert_eq!(
        explorer::problems_except(&mut page, &[]),
        Vec::<String>::new()
    );
}

/// The analyses asked by the /api/update requests sent after event `from`:
/// (members, set) per request.
fn updates_since(page: &mut Page, from: usize) -> Vec<(Vec<String>, serde_json::Value)> {
    page.requests(from)
        .iter()
        .filter(|(_, url, _)| url.contains("/api/update"))
        .filter_map(|(_, _, body)| serde_json::from_str(body.as_deref()?).ok())
        .map(|body: serde_json::Value| (members(&body), body["set"].clone()))
        .collect()
}

/// The analyses an `/api/update` body asks for (its members but `set`).
fn members(body: &serde_json::Value) -> Vec<String> {
    body.as_object()
        .unwrap()
        .keys()
        .filter(|k| *k != "set")
        .cloned()
        .collect()
}

#[test]
fn an_off_screen_figure_is_asked_and_drawn_when_it_comes_into_view() {
    let test = "explore off screen";
    let Some((_server, mut page)) = explorer::open(test, &["paper"]) else {
        return;
    };
    let before = page_f1(&mut page);
    let from = page.events().len();
    page.focus("input[type=range][data-param=c2]").unwrap();
    page.eval("window.scrollTo(0, 0)").unwrap();
    page.press("ArrowRight").unwrap();
    explorer::wait_f1_change(&mut page, test, &before);
    let moved = updates_since(&mut page, from);
    let (asked, set) = moved.last().expect("the move asked an update").clone();
    assert!(
        asked.iter().any(|m| m == "modes") && !asked.iter().any(|m| m == "map" || m == "frf"),
        "at the page's top the move asked {asked:?}"
    );
    // The map comes into view: its analysis is asked for the moved state,
    // and drawn.
    let from = page.events().len();
    page.eval("performance.clearMeasures()").unwrap();
    page.rect("#map").unwrap();
    page.wait_until(
        "performance.getEntriesByName('draw map').length > 0 && document.body.dataset.state === 'ready'",
        explorer::READY,
        "the map drawn once in view",
    )
    .unwrap_or_else(|e| panic!("{test}: {e}"));
    let revealed = updates_since(&mut page, from);
    assert!(
        revealed
            .iter()
            .any(|(members, s)| members.iter().any(|m| m == "map") && *s == set),
        "no map asked for {set} once in view: {revealed:?}"
    );
    assert_eq!(page.problems(), Vec::<String>::new());
}

/// The map's two parameters, from the map of the last /api/update request
/// that asked one (`"map": {"x": "c1=…", …}`).
fn last_set_axes(page: &mut Page) -> (String, String) {
    let requests = page.requests(0);
    let body: serde_json::Value = requests
        .iter()
        .rev()
        .filter(|(_, url, _)| url.contains("/api/update"))
        .filter_map(|(_, _, body)| serde_json::from_str(body.as_deref()?).ok())
        .find(|body: &serde_json::Value| body["map"].is_object())
        .expect("the page asked for a map");
    let name = |axis: &str| {
        body["map"][axis]
            .as_str()
            .and_then(|s| s.split('=').next())
            .unwrap_or_else(|| panic!("map request {body}"))
            .to_string()
    };
    (name("x"), name("y"))
}

#[test]
fn the_animation_advances_and_pauses() {
    let Some((_server, mut page)) = explorer::open("explore animation", &["paper"]) else {
        return;
    };
    let time = |page: &mut Page| -> f64 {
        page.attribute("#animation", "data-time")
            .unwrap()
            .as_str()
            .unwrap()
            .parse()
            .unwrap()
    };
    let t0 = time(&mut page);
    page.click("#play").unwrap();
    page.wait_until(
        &format!("Number(document.querySelector('#animation').dataset.time) > {t0} + 0.2"),
        Duration::from_secs(30),
        "the animation's time to advance",
    )
    .unwrap();
    page.click("#play").unwrap();
    let paused = time(&mut page);
    std::thread::sleep(Duration::from_millis(300));
    assert_eq!(time(&mut page), paused, "the animation runs on after pause");
    page.click("#step").unwrap();
    page.wait_until(
        &format!("Number(document.querySelector('#animation').dataset.time) > {paused}"),
        Duration::from_secs(10),
        "a step",
    )
    .unwrap();
    assert_eq!(page.problems(), Vec::<String>::new());
}

/// Slider moves measured per screen: 20 in the test suite (its bounds are
/// 2 × the worst reached, which 20 moves tell as well as 50), and what
/// `BEATLAB_LATENCY_MOVES` says for a measurement (bench/README.md's
/// figures: 50, median and p95). Each move with its idle twin costs
/// ≈ 0.15 s: 50 moves made this test 14 s of the suite's run (issue 27).
fn moves() -> usize {
    match std::env::var("BEATLAB_LATENCY_MOVES") {
        Ok(v) => v
            .parse()
            .ok()
            .filter(|&n: &usize| n >= 10)
            .unwrap_or_else(|| {
                panic!("BEATLAB_LATENCY_MOVES = {v:?}: give a count of at least 10")
            }),
        Err(_) => 20,
    }
}

/// What a slider move on the paper's model is held to in this test: the
/// worst of what was reached on this shared 2-core machine while the other
/// helpers built (load 5–9, beside the other browser tests as `cargo test`
/// runs them: the 100-DOF chain's test makes the p95; alone the medians are
/// about half; bench/README.md, "Explorer"), times MARGIN — a pathology fails it, the
/// machine's load does not. Per screen, (answer median, answer p95, drawn
/// median, drawn p95) in ms: the page at its top (the figures on screen of
/// a 1280 × 900 window: the table, the animation), and every figure on
/// screen (a window 7000 px tall: all six analyses asked, every figure
/// drawn). The goal (16 ms to the answer) is for a quiet machine.
const REACHED_TOP_MS: [f64; 4] = [141.0, 504.0, 180.0, 540.0];
const REACHED_ALL_MS: [f64; 4] = [217.0, 1464.0, 282.0, 1555.0];
const MARGIN: f64 = 2.0;

/// The value at quantile `q` (nearest rank) of sorted `values`.
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let rank = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[rank - 1]
}

/// The renderer's main-thread totals so far, s (the DevTools Performance
/// domain's TaskDuration, ScriptDuration, LayoutDuration,
/// RecalcStyleDuration).
fn main_thread(page: &mut Page) -> std::collections::BTreeMap<String, f64> {
    let _ = page.call("Performance.enable", serde_json::json!({}));
    let metrics = page
        .call("Performance.getMetrics", serde_json::json!({}))
        .unwrap_or_default();
    metrics["metrics"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|m| Some((m["name"].as_str()?.to_string(), m["value"].as_f64()?)))
        .filter(|(name, _)| name.ends_with("Duration"))
        .map(|(name, v)| (name.trim_end_matches("Duration").to_string(), v))
        .collect()
}

/// [`moves`]() moves of the c2 slider (ArrowRight), each to ready; prints
/// and checks the answer and drawing times against `reached`, and returns
/// the names of the analyses the last move asked.
fn slider_moves(
    server: &explorer::Explorer,
    page: &mut Page,
    test: &str,
    screen: &str,
    reached: [f64; 4],
) -> Vec<String> {
    let moves = moves();
    page.focus("input[type=range][data-param=c2]").unwrap();
    explorer::wait_ready(page, test);
    page.eval("performance.clearMeasures(); performance.clearMarks('updated'); performance.clearMarks('answered'); performance.clearResourceTimings()")
        .unwrap();
    let from = page.events().len();
    let cpu_before = server.cpu_ms();
    let browser_before = page.browser_cpu_ms();
    let main_before = main_thread(page);
    let timings: Vec<Timing> = (0..moves)
        .map(|_| latency_ms(page, test, |page| page.press("ArrowRight").unwrap()))
        .collect();
    let server_cpu = cpu_before.zip(server.cpu_ms()).map_or_else(
        || "unknown".to_string(),
        |(a, b)| format!("{:.1} ms", (b - a) / moves as f64),
    );
    let browser_after = page.browser_cpu_ms();
    let main_after = main_thread(page);
    let main_split: Vec<String> = main_after
        .iter()
        .map(|(k, v)| {
            let per_move = (v - main_before.get(k).copied().unwrap_or(0.0)) * 1e3 / moves as f64;
            format!("{k} {per_move:.1} ms")
        })
        .collect();
    // The harness's own share: the same reads of the page, with no move
    // (each eval is a DevTools round trip the renderer and browser serve).
    for _ in 0..moves {
        page.eval("delete document.body.dataset.latencyMs").unwrap();
        page.wait_until(
            "document.body.dataset.state === 'ready'",
            explorer::READY,
            "ready",
        )
        .unwrap();
        let _ = page.attribute("body", "data-answer-ms");
        let _ = page.attribute("body", "data-state");
        std::thread::sleep(std::time::Duration::from_millis(40));
    }
    let idle_after = page.browser_cpu_ms();
    let browser_cpu: Vec<String> = browser_after
        .iter()
        .filter(|(kind, _)| !matches!(kind.as_str(), "storage" | "zygote"))
        .map(|(kind, ms)| {
            let per_move = (ms - browser_before.get(kind).copied().unwrap_or(0.0)) / moves as f64;
            let idle = (idle_after.get(kind).copied().unwrap_or(0.0) - ms) / moves as f64;
            format!("{kind} {per_move:.1} ms (without a move {idle:.1})")
        })
        .collect();
    // Each move ended in one answer and one "updated" mark (the page's own:
    // after the last figure's drawing), and each drawing is a measure.
    let marks = page
        .eval("[performance.getEntriesByName('answered').length, performance.getEntriesByName('updated').length]")
        .unwrap();
    assert_eq!(
        marks,
        serde_json::json!([moves, moves]),
        "{screen}: answered, updated marks"
    );
    let requests = page.requests(from);
    let updates: Vec<_> = requests
        .iter()
        .filter(|(_, url, _)| url.contains("/api/"))
        .collect();
    assert!(
        updates
            .iter()
            .all(|(_, url, _)| url.contains("/api/update")),
        "{screen}: one route for a move: {updates:?}"
    );
    assert!(
        updates.len() >= moves,
        "{screen}: {} requests",
        updates.len()
    );
    let last: serde_json::Value =
        serde_json::from_str(updates.last().unwrap().2.as_deref().unwrap()).unwrap();
    let asked = members(&last);
    // The fetches' own phases (Resource Timing): queued, request sent →
    // first byte of the answer, the answer's bytes; medians.
    let phases = page
        .eval(
            "(() => { const e = performance.getEntriesByType('resource').filter(r => r.name.includes('/api/update')); \
             const med = f => { const v = e.map(f).sort((a, b) => a - b); return v.length ? v[v.length >> 1].toFixed(2) : 'none'; }; \
             return `queued ${med(r => r.requestStart - r.startTime)} ms, sent → first byte ${med(r => r.responseStart - r.requestStart)} ms, \
             body ${med(r => r.responseEnd - r.responseStart)} ms, ${med(r => r.encodedBodySize)} bytes (${e.length}×); \
             the server (Server-Timing): ${[...new Set(e.flatMap(r => r.serverTiming.map(t => t.name)))].map(n => \
             `${n} ${med(r => (r.serverTiming.find(t => t.name === n) || {duration: NaN}).duration)} ms`).join(', ')}`; })()",
        )
        .unwrap();
    let draws = page
        .eval(
            "(() => { const by = {}; for (const e of performance.getEntriesByType('measure')) \
             (by[e.name.replace(/^draw /, '')] ||= []).push(e.duration); \
             return Object.entries(by).map(([k, v]) => { v.sort((a, b) => a - b); \
             return `${k} ${v[v.length >> 1].toFixed(2)} ms (${v.length}×)`; }).join(', '); })()",
        )
        .unwrap();
    let (answer, _) = median(timings.iter().map(|t| t.answer_ms).collect());
    let (drawn, all) = median(timings.iter().map(|t| t.drawn_ms).collect());
    let answers = median(timings.iter().map(|t| t.answer_ms).collect()).1;
    let got = [
        answer,
        quantile(&answers, 0.95),
        drawn,
        quantile(&all, 0.95),
    ];
    notice(&format!(
        "explorer latency in the browser (paper model, {screen}; asks {asked:?}): slider move \
         input → answer in hand median {:.1} ms, p95 {:.1} ms; input → every figure on screen drawn \
         median {:.1} ms, p95 {:.1} ms (min {:.1}, max {:.1}) over {moves} moves; \
         per drawing and the parse, median: {}; the fetch: {}; CPU per move: the server {server_cpu}, the browser's {}; the renderer's main thread per move (Performance.getMetrics): {}",
        got[0],
        got[1],
        got[2],
        got[3],
        all[0],
        all[all.len() - 1],
        draws.as_str().unwrap_or_default(),
        phases.as_str().unwrap_or_default(),
        browser_cpu.join(", "),
        main_split.join(", ")
    ));
    assert!(
        timings.iter().all(|t| t.answer_ms > 0.0
            && t.answer_ms <= t.drawn_ms
            && t.drawn_ms < SANE_LATENCY_MS),
        "{screen}: {timings:?}"
    );
    for (k, what) in ["answer median", "answer p95", "drawn median", "drawn p95"]
        .iter()
        .enumerate()
    {
        assert!(
            got[k] <= MARGIN * reached[k],
            "{screen}: slider move {what} {:.1} ms: above {MARGIN} × the {} ms reached; {timings:?}",
            got[k],
            reached[k]
        );
    }
    asked
}

#[test]
fn latency_of_a_slider_move() {
    let test = "explore slider latency";
    let Some((server, mut page)) = explorer::open(test, &["paper"]) else {
        return;
    };
    let top = slider_moves(
        &server,
        &mut page,
        test,
        "the page's top on screen",
        REACHED_TOP_MS,
    );
    assert!(
        top.iter().any(|m| m == "modes") && top.len() < 6,
        "at the page's top a move asks {top:?}"
    );
    // Every figure on screen: all six analyses, every figure drawn.
    page.call(
        "Emulation.setDeviceMetricsOverride",
        serde_json::json!({"width": 1280, "height": 7000, "deviceScaleFactor": 1, "mobile": false}),
    )
    .unwrap();
    page.eval("window.scrollTo(0, 0)").unwrap();
    // The figures come into view at the next frames: their stale analyses
    // are asked then (the update of what came into view), before the moves.
    page.eval("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 50))))")
        .unwrap();
    explorer::wait_ready(&mut page, test);
    let all = slider_moves(
        &server,
        &mut page,
        test,
        "every figure on screen",
        REACHED_ALL_MS,
    );
    assert_eq!(
        all,
        ["frf", "map", "modes", "simulate", "sweep", "tune"],
        "with every figure on screen a move asks every analysis"
    );
    assert_eq!(
        explorer::problems_but_unbuilt(&mut page),
        Vec::<String>::new()
    );
}

#[test]
fn latency_of_a_200_by_200_map() {
    let test = "explore map latency";
    let Some((_server, mut page)) = explorer::open(test, &["paper"]) else {
        return;
    };
    page.rect("#map").unwrap();
    // In view at the next frames (then its choosers' changes ask it).
    page.eval("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 50))))")
        .unwrap();
    explorer::wait_ready(&mut page, test);
    let mut map = Vec::new();
    for _ in 0..3 {
        latency_ms(&mut page, test, |page| map_side(page, 50));
        let from = page.events().len();
        map.push(latency_ms(&mut page, test, |page| map_side(page, 200)).drawn_ms);
        let asked = page.requests(from);
        assert!(
            asked
                .iter()
                .any(|(_, url, body)| url.contains("/api/update")
                    && body
                        .as_deref()
                        .is_some_and(|b| b.contains("\"map\":") && b.contains(":200\""))),
            "no 200-cell map asked: {asked:?}"
        );
    }
    let has_image = page
        .eval("document.querySelector('#map svg image')?.getAttribute('href') ? 1 : 0")
        .unwrap();
    assert_eq!(has_image, 1, "the map has its image");
    let (median_ms, all) = median(map);
    notice(&format!(
        "explorer latency in the browser (paper model): 200 × 200 map redraw median {median_ms:.1} ms (of {all:?})"
    ));
    assert!(
        all.iter().all(|ms| *ms > 0.0 && *ms < SANE_LATENCY_MS),
        "{all:?}"
    );
    assert_eq!(page.problems(), Vec::<String>::new());
}
