//! Subscript markup for every text the crate draws (titles, axis labels,
//! legend entries, annotation labels, colour-bar labels).
//!
//! Unicode has subscript digits but no subscript b, d or most letters, so a
//! label such as "T_b" is written in a small markup and drawn as runs:
//!
//! * `_x` makes the one character `x` after the underscore a subscript
//!   (`T_b`, `f_i`, `ω_2`);
//! * `_{…}` makes everything up to the matching `}` a subscript
//!   (`f_{d,1}`, `x_{12}`);
//! * `\_`, `\{`, `\}` and `\\` are a literal `_`, `{`, `}` and `\`
//!   ([`escape`] writes them, for names taken from a model file);
//! * a trailing `_`, or `_{` without its `}`, is literal text.
//!
//! A subscript run is drawn at [`SUB_SIZE`] of the surrounding size with
//! its baseline [`SUB_DROP`] of the surrounding size lower; its advance is
//! measured at that size, so a label's width is the sum of its runs'. Text
//! without markup is one normal run and is drawn exactly as before.

/// Size of a subscript as a fraction of the surrounding font size.
pub(crate) const SUB_SIZE: f64 = 0.7;

/// Drop of a subscript's baseline below the surrounding baseline, as a
/// fraction of the surrounding font size.
pub(crate) const SUB_DROP: f64 = 0.22;

/// Whether a run sits on the baseline or below it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Level {
    Normal,
    Sub,
}

/// A piece of text drawn at one level.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Run {
    pub text: String,
    pub level: Level,
}

/// Splits `s` into runs (adjacent runs of one level are merged; no run is
/// empty).
pub(crate) fn parse(s: &str) -> Vec<Run> {
    let mut runs: Vec<Run> = Vec::new();
    let mut push = |text: &str, level: Level| {
        if text.is_empty() {
            return;
        }
        match runs.last_mut() {
            Some(last) if last.level == level => last.text.push_str(text),
            _ => runs.push(Run {
                text: text.to_string(),
                level,
            }),
        }
    };
    let chars: Vec<char> = s.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let ch = chars[i];
        let next = chars.get(i + 1).copied();
        match (ch, next) {
            ('\\', Some(e @ ('_' | '{' | '}' | '\\'))) => {
                push(&e.to_string(), Level::Normal);
                i += 2;
            }
            ('_', Some('{')) => match chars[i + 2..].iter().position(|&c| c == '}') {
                Some(len) => {
                    let inner: String = chars[i + 2..i + 2 + len].iter().collect();
                    push(&inner, Level::Sub);
                    i += len + 3;
                }
                None => {
                    push("_{", Level::Normal);
                    i += 2;
                }
            },
            ('_', Some(c)) => {
                push(&c.to_string(), Level::Sub);
                i += 2;
            }
            _ => {
                push(&ch.to_string(), Level::Normal);
                i += 1;
            }
        }
    }
    runs
}

/// A run placed for drawing: its offset along the text from the start of
/// the label, the drop of its baseline (towards the bottom of the glyphs)
/// and its font size, all in the units of the size passed to [`layout`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Placed {
    pub text: String,
    pub dx: f64,
    pub drop: f64,
    pub size: f64,
}

/// Places the runs of `s` at font size `size`; `width(text, size)` measures
/// a run. Returns the runs and the total advance.
///
/// # Errors
/// Whatever `width` returns.
pub(crate) fn layout<E>(
    s: &str,
    size: f64,
    mut width: impl FnMut(&str, f64) -> Result<f64, E>,
) -> Result<(Vec<Placed>, f64), E> {
    let mut x = 0.0;
    let mut out = Vec::new();
    for run in parse(s) {
        let (sz, drop) = match run.level {
            Level::Normal => (size, 0.0),
            Level::Sub => (SUB_SIZE * size, SUB_DROP * size),
        };
        let w = width(&run.text, sz)?;
        out.push(Placed {
            text: run.text,
            dx: x,
            drop,
            size: sz,
        });
        x += w;
    }
    Ok((out, x))
}

/// `s` with every markup character escaped, so that it is drawn literally.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        if matches!(ch, '_' | '{' | '}' | '\\') {
            out.push('\\');
        }
        out.push(ch);
    }
    out
}

/// Whether `s` contains markup (if not, it is one normal run equal to `s`).
pub(crate) fn is_plain(s: &str) -> bool {
    !s.contains(['_', '\\'])
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
