//! Moved from `crates/beatlab-plot/src/markup.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab_plot::__internals::markup::*;

fn runs(s: &str) -> Vec<(&'static str, String)> {
    parse(s)
        .into_iter()
        .map(|r| {
            let tag = match r.level {
                Level::Normal => "n",
                Level::Sub => "s",
            };
            (tag, r.text)
        })
        .collect()
}

fn r(list: &[(&'static str, &str)]) -> Vec<(&'static str, String)> {
    list.iter().map(|(t, s)| (*t, s.to_string())).collect()
}

#[test]
fn one_character_and_braced_subscripts() {
    assert_eq!(
        runs("T_b = 0.365 s"),
        r(&[("n", "T"), ("s", "b"), ("n", " = 0.365 s")])
    );
    assert_eq!(runs("ω_2"), r(&[("n", "ω"), ("s", "2")]));
    assert_eq!(
        runs("f_{d,1} = 2.9 Hz"),
        r(&[("n", "f"), ("s", "d,1"), ("n", " = 2.9 Hz")])
    );
    assert_eq!(
        runs("|f − f_i|/f_i"),
        r(&[("n", "|f − f"), ("s", "i"), ("n", "|/f"), ("s", "i")])
    );
    // Adjacent subscripts merge into one run.
    assert_eq!(runs("x_1_2"), r(&[("n", "x"), ("s", "12")]));
}

#[test]
fn plain_text_is_one_run_and_escapes_are_literal() {
    assert_eq!(runs("Displacement"), r(&[("n", "Displacement")]));
    assert!(parse("").is_empty());
    assert_eq!(runs(r"k\_left"), r(&[("n", "k_left")]));
    assert_eq!(runs("a_"), r(&[("n", "a_")]));
    assert_eq!(runs("a_{b"), r(&[("n", "a_{b")]));
    for name in ["k_left", "m{1}", r"a\b", "_x_{y}", "plain"] {
        assert_eq!(runs(&escape(name)), r(&[("n", name)]), "{name}");
    }
    assert!(is_plain("x1 (m)") && !is_plain("T_b") && !is_plain(r"a\_"));
}

#[test]
fn subscript_runs_are_smaller_lower_and_advance_by_their_width() {
    // A monospaced stand-in measure: half an em per character.
    let width =
        |t: &str, size: f64| -> Result<f64, ()> { Ok(0.5 * size * t.chars().count() as f64) };
    let (placed, total) = layout("T_b = 1 s", 20.0, width).unwrap();
    assert_eq!(placed.len(), 3);
    let (t, b, rest) = (&placed[0], &placed[1], &placed[2]);
    assert_eq!(
        (t.text.as_str(), t.dx, t.drop, t.size),
        ("T", 0.0, 0.0, 20.0)
    );
    assert_eq!(b.text, "b");
    assert!(b.size < t.size && b.drop > 0.0);
    assert_eq!((b.size, b.drop), (SUB_SIZE * 20.0, SUB_DROP * 20.0));
    // Each run starts where the previous one ends.
    assert_eq!(b.dx, 10.0);
    assert_eq!(rest.dx, 10.0 + 0.5 * (SUB_SIZE * 20.0));
    assert_eq!(total, rest.dx + 0.5 * 20.0 * 6.0);
    assert_eq!(rest.drop, 0.0);
    // A subscript is narrower than the same text set normally.
    let (_, sub) = layout("_{abc}", 20.0, width).unwrap();
    let (_, normal) = layout("abc", 20.0, width).unwrap();
    assert!(sub < normal);
}
