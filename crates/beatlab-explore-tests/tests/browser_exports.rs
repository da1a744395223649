//! The explorer's exports, downloaded by a real browser and checked by
//! other readers: the model's TOML runs through `beatlab modes` and gives the
//! page's f1; the numbers' JSON parses (serde_json) and holds the same f1; a
//! figure's PNG decodes (the png crate) at twice its SVG's size and is a
//! picture; a figure's SVG is well-formed XML with an `<svg>` root in the
//! SVG namespace (checked by the browser's strict XML parser, `DOMParser`
//! with `image/svg+xml`, in a blank page, so no Rust XML crate is compiled);
//! a figure exported in the task that scrolls it into view, its analysis
//! stale, is its drawing of the current state (the export waits for it).
//!
//! And the page's screenshot at 1280 × 900 is a picture, not a blank page;
//! with `BEATLAB_BLESS=1` it is written to `docs/explore.png` (the GUIDE's
//! picture of the explorer), as the golden tests bless.

use std::path::Path;
use std::time::Duration;

use serde_json::json;

use crate::browser::cdp::{Download, Page};
use crate::browser::explorer::{self, page_f1};
use crate::browser::{image, notice};

const DOWNLOAD: Duration = Duration::from_secs(60);

/// Clicks `selector` and returns the one download it starts.
fn download(page: &mut Page, selector: &str) -> Download {
    let from = page.events().len();
    page.click(selector).unwrap();
    let mut done = page
        .downloads(from, 1, DOWNLOAD)
        .unwrap_or_else(|e| panic!("{selector}: {e}; problems: {:?}", page.problems()));
    done.remove(0)
}

#[test]
fn the_model_and_numbers_export_as_valid_files() {
    let test = "explore exports";
    let Some((_server, mut page)) = explorer::open(test, &["paper"]) else {
        return;
    };
    // A changed model, so that the TOML must carry the change.
    let before = page_f1(&mut page);
    page.focus("input[type=range][data-param=c3]").unwrap();
    page.press("ArrowRight").unwrap();
    page.press("ArrowRight").unwrap();
    let f1 = explorer::wait_f1_change(&mut page, test, &before);

    let toml = download(&mut page, "#export-toml");
    assert!(
        toml.suggested_name.ends_with(".toml"),
        "{}",
        toml.suggested_name
    );
    let named = toml.path.with_extension("toml");
    std::fs::copy(&toml.path, &named).unwrap();
    let path = named.to_str().unwrap();
    assert_eq!(
        explorer::f1_text(&explorer::modes_json(path, &[])),
        f1,
        "f1 of the exported model"
    );

    let numbers = download(&mut page, "#export-json");
    assert!(
        numbers.suggested_name.ends_with(".json"),
        "{}",
        numbers.suggested_name
    );
    let numbers: serde_json::Value = serde_json::from_slice(&std::fs::read(&numbers.path).unwrap())
        .expect("the JSON export parses");
    // serde_json (without `float_roundtrip`) may read the last bit
    // differently from `str::parse`.
    let json_f1 = numbers["modes"]["modes"][0]["frequency_hz"]
        .as_f64()
        .expect("f1 in the numbers' JSON");
    let page_f1: f64 = f1.parse().unwrap();
    assert!(
        (json_f1 - page_f1).abs() <= 4.0 * f64::EPSILON * page_f1,
        "f1 {json_f1} in the numbers' JSON, {page_f1} on the page"
    );

    assert_eq!(
        explorer::problems_but_unbuilt(&mut page),
        Vec::<String>::new()
    );
}

#[test]
fn figures_export_as_valid_png_and_svg() {
    let test = "explore figure exports";
    let Some((_server, mut page)) = explorer::open(test, &["paper"]) else {
        return;
    };
    let png = download(&mut page, "button[data-export=png][data-figure=history]");
    assert!(
        png.suggested_name.ends_with(".png"),
        "{}",
        png.suggested_name
    );
    let picture = image::content(&std::fs::read(&png.path).unwrap()).unwrap();
    let size = page.eval("(() => { const b = document.querySelector('#history svg').viewBox.baseVal; return [b.width, b.height]; })()").unwrap();
    assert_eq!(
        json!([picture.width, picture.height]),
        json!([
            size[0].as_f64().unwrap() as u32 * 2,
            size[1].as_f64().unwrap() as u32 * 2
        ]),
        "the PNG is twice the SVG's size"
    );
    assert!(picture.is_picture(16), "the history's PNG: {picture:?}");

    let svg = download(&mut page, "button[data-export=svg][data-figure=map]");
    assert!(
        svg.suggested_name.ends_with(".svg"),
        "{}",
        svg.suggested_name
    );
    let text = std::fs::read_to_string(&svg.path).unwrap();
    page.goto("about:blank", DOWNLOAD).unwrap();
    let root = page
        .eval(&format!(
            "(() => {{ const d = new DOMParser().parseFromString({}, 'image/svg+xml'); \
             if (d.getElementsByTagName('parsererror').length) return 'parsererror: ' + d.documentElement.textContent; \
             return d.documentElement.namespaceURI + ' ' + d.documentElement.localName; }})()",
            json!(text)
        ))
        .unwrap();
    assert_eq!(root, "http://www.w3.org/2000/svg svg", "the map's SVG");
    assert_eq!(
        explorer::problems_except(&mut page, &[]),
        Vec::<String>::new()
    );
}

/// Runs `script` (one task: nothing of the page runs between its
/// statements) and returns the one download it starts.
fn download_by(page: &mut Page, script: &str) -> Download {
    let from = page.events().len();
    page.eval(script).unwrap();
    let mut done = page
        .downloads(from, 1, DOWNLOAD)
        .unwrap_or_else(|e| panic!("{script}: {e}; problems: {:?}", page.problems()));
    done.remove(0)
}

#[test]
fn a_figure_exported_as_it_comes_into_view_is_its_current_drawing() {
    let test = "explore export on reveal";
    let Some((_server, mut page)) = explorer::open(test, &["paper"]) else {
        return;
    };
    let export = "document.querySelector('button[data-export=svg][data-figure=sweep]').click()";
    // At the page's top the sweep is off screen, drawn by the first load.
    let before = std::fs::read(download_by(&mut page, export).path).unwrap();
    // A move asks only what is on screen: the sweep's drawing is now old.
    page.focus("input[type=range][data-param=c2]").unwrap();
    for _ in 0..3 {
        page.press("ArrowRight").unwrap();
    }
    explorer::wait_ready(&mut page, test);
    // Scrolled into view and exported in the same task, before the page
    // has seen it come into view or asked its sweep.
    let revealed = download_by(
        &mut page,
        &format!("document.querySelector('#sweep').scrollIntoView(); {export}"),
    );
    let revealed = std::fs::read(revealed.path).unwrap();
    explorer::wait_ready(&mut page, test);
    let settled = std::fs::read(download_by(&mut page, export).path).unwrap();
    assert_ne!(before, settled, "the move changed the sweep's drawing");
    assert!(
        revealed == settled,
        "the export as the sweep came into view is its drawing of the current state \
         ({} bytes), not the one before the move ({} bytes; got {} bytes, {})",
        settled.len(),
        before.len(),
        revealed.len(),
        if revealed == before {
            "the old drawing"
        } else {
            "another"
        }
    );
    assert_eq!(
        explorer::problems_but_unbuilt(&mut page),
        Vec::<String>::new()
    );
}

#[test]
fn the_screenshot_is_a_picture() {
    let test = "explore screenshot";
    let Some((_server, mut page)) = explorer::open(test, &["paper"]) else {
        return;
    };
    page.eval("window.scrollTo(0, 0)").unwrap();
    // Let the last frame paint.
    page.eval("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        .unwrap();
    let png = page.screenshot().unwrap();
    let shot = image::content(&png).unwrap();
    assert_eq!((shot.width, shot.height), crate::browser::chromium::WINDOW);
    assert!(shot.is_picture(64), "the explorer's screenshot: {shot:?}");
    if std::env::var_os("BEATLAB_BLESS").is_some() {
        let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/explore.png");
        std::fs::write(&docs, &png).unwrap();
        notice(&format!("wrote {} ({} bytes)", docs.display(), png.len()));
    }
}
