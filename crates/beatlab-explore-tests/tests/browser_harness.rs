//! The browser harness tested on its own, against the static fixture site
//! (`tests/browser/fixture.rs`): each detector must see the fault it exists
//! for (a console error, an exception, a rejected promise, a 404, a refused
//! connection), and stay quiet on a clean page; input, screenshots,
//! downloads and timeouts do what the explorer's tests rely on.

use std::time::{Duration, Instant};

use crate::browser::{self, fixture, image};

const LOAD: Duration = Duration::from_secs(30);

/// The problems each of `paths` of the fixture site leaves, visited in
/// turn by one page, after its load event and a moment for late events.
fn problems_of(test: &str, paths: &[&str]) -> Option<Vec<Vec<String>>> {
    let mut page = browser::page(test)?;
    let site = fixture::serve();
    let mut all = Vec::new();
    for path in paths {
        let from = page.events().len();
        page.goto(&format!("{site}{path}"), LOAD).unwrap();
        std::thread::sleep(Duration::from_millis(200));
        all.push(page.problems_since(from));
    }
    Some(all)
}

#[test]
fn a_clean_page_has_no_problem_and_takes_real_input() {
    let Some(mut page) = browser::page("harness clean page") else {
        return;
    };
    page.goto(&fixture::serve(), LOAD).unwrap();
    page.wait_until(
        "document.body.dataset.state === 'ready'",
        LOAD,
        "the page's script",
    )
    .unwrap();
    // A promise is awaited.
    assert_eq!(
        page.eval("new Promise(r => setTimeout(() => r(6 * 7), 50))")
            .unwrap(),
        42
    );
    // ArrowRight on the focused range steps it and fires `input`.
    page.focus("#range").unwrap();
    page.press("ArrowRight").unwrap();
    page.press("ArrowRight").unwrap();
    let value = page
        .wait_until(
            "document.body.dataset.value",
            LOAD,
            "the range's input event",
        )
        .unwrap();
    assert_eq!(value, "7");
    // A dispatched click is a trusted click on the element under it.
    page.click("#button").unwrap();
    let clicked = page
        .wait_until("document.body.dataset.clicked", LOAD, "the click")
        .unwrap();
    assert_eq!(clicked, "true");
    assert_eq!(page.problems(), Vec::<String>::new());
}

#[test]
fn console_errors_exceptions_and_rejections_are_problems() {
    let cases = [
        ("/console-error", "console.error: boom from the page"),
        ("/exception", "thrown by the page"),
        ("/rejection", "rejected by the page"),
        ("/blank", ""),
    ];
    let Some(found) = problems_of("harness console", &cases.map(|c| c.0)) else {
        return;
    };
    for ((path, expected), problems) in cases.into_iter().zip(found) {
        if expected.is_empty() {
            assert_eq!(
                problems,
                Vec::<String>::new(),
                "{path}: the problems of earlier pages"
            );
            continue;
        }
        assert!(
            problems.iter().any(|p| p.contains(expected)),
            "{path}: {expected:?} not among {problems:?}"
        );
    }
}

#[test]
fn failed_requests_are_problems() {
    let Some(found) = problems_of("harness requests", &["/missing", "/unreachable"]) else {
        return;
    };
    let [missing, refused] = &found[..] else {
        unreachable!()
    };
    assert!(
        missing
            .iter()
            .any(|p| p.starts_with("HTTP 404") && p.ends_with("/missing.png")),
        "the 404 of /missing.png not among {missing:?}"
    );
    assert!(
        refused
            .iter()
            .any(|p| p.starts_with("request failed") && p.contains("ERR_CONNECTION_REFUSED")),
        "the refused connection not among {refused:?}"
    );
}

#[test]
fn icons_are_fetched_and_a_missing_one_is_a_problem() {
    // Headless Chromium fetches no icon by itself: `icon_problems` does.
    let Some(mut page) = browser::page("harness icons") else {
        return;
    };
    let site = fixture::serve();
    page.goto(&site, LOAD).unwrap();
    let problems = page.icon_problems().unwrap();
    // The fixture names /favicon.svg but has no /favicon.ico.
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert!(
        problems[0].contains("/favicon.ico: status 404"),
        "{problems:?}"
    );
    page.goto(&format!("{site}/no-icon"), LOAD).unwrap();
    assert_eq!(page.icon_problems().unwrap().len(), 1);
}

#[test]
fn screenshots_tell_a_picture_from_a_blank_page() {
    let Some(mut page) = browser::page("harness screenshot") else {
        return;
    };
    let site = fixture::serve();
    page.goto(&format!("{site}/blank"), LOAD).unwrap();
    let blank = image::content(&page.screenshot().unwrap()).unwrap();
    assert_eq!((blank.width, blank.height), browser::chromium::WINDOW);
    assert_eq!(blank.colours, 1, "{blank:?}");
    assert!(!blank.is_picture(2), "{blank:?}");
    page.goto(&site, LOAD).unwrap();
    page.wait_until(
        "document.body.dataset.state === 'ready'",
        LOAD,
        "the canvas",
    )
    .unwrap();
    let drawn = image::content(&page.screenshot().unwrap()).unwrap();
    assert!(drawn.is_picture(50), "{drawn:?}");
}

#[test]
fn a_download_lands_in_the_page_directory() {
    let Some(mut page) = browser::page("harness download") else {
        return;
    };
    page.goto(&fixture::serve(), LOAD).unwrap();
    page.wait_until(
        "document.body.dataset.state === 'ready'",
        LOAD,
        "the page's script",
    )
    .unwrap();
    let from = page.events().len();
    page.click("#download").unwrap();
    let downloads = page.downloads(from, 1, LOAD).unwrap();
    assert_eq!(downloads[0].suggested_name, "hello.txt");
    assert_eq!(
        std::fs::read_to_string(&downloads[0].path).unwrap(),
        "hello from the page\n"
    );
}

#[test]
fn a_hung_page_fails_in_bounded_time() {
    let Some(mut page) = browser::page("harness timeout") else {
        return;
    };
    page.goto(&format!("{}/blank", fixture::serve()), LOAD)
        .unwrap();
    let start = Instant::now();
    let waited = page.wait_until("false", Duration::from_millis(300), "what never comes");
    assert!(waited.unwrap_err().contains("timed out"));
    let timeout = Duration::from_secs(1);
    page.set_command_timeout(timeout);
    // A promise that never settles, then a renderer stuck in a loop.
    let never = page.eval("new Promise(() => {})").unwrap_err();
    assert!(never.contains("timed out"), "{never}");
    let stuck = page.eval("for (;;) {}").unwrap_err();
    assert!(stuck.contains("timed out"), "{stuck}");
    let elapsed = start.elapsed();
    assert!(
        elapsed < Duration::from_millis(300) + 2 * timeout + Duration::from_secs(5),
        "the three waits took {elapsed:?}"
    );
}
