//! `beatlab tune --vary … --target …`: args → [`TuneOptions`] →
//! [`Study::tune`] → text or JSON, `--out DIR` (`solutions.csv`,
//! `curve.csv`, `summary.json`, `curve.png` over the T_b map) and
//! `--write-model`; every file committed together, none on an error.
//!
//! An unmet design prints its closest point and ends with
//! [`Outcome::Unmet`] (exit status 1).

use super::model_file::tuned_model_file;
use crate::cli::TuneArgs;
use crate::commands::load_study;
use crate::format::g;
use crate::output::{commit_all, AtomicFile};
use crate::Outcome;
use beatlab::facade::{LeastChange, Search, TuneOptions, TuneResult, TuneStatus, TunedPoint};
use std::fmt::Write as _;
use std::io::Write;

mod files;

pub fn run(args: &TuneArgs) -> anyhow::Result<Outcome> {
    let study = load_study(&args.model)?;
    let t = &args.targets;
    let defaults = Search::default();
    let options = TuneOptions {
        vary: args.vary.clone(),
        targets: t.target.clone(),
        search: Search {
            starts: t.starts.unwrap_or(defaults.starts).max(1),
            seed: args.seed.unwrap_or(defaults.seed),
            ..defaults
        },
    };
    let result = study.tune(&options).map_err(named)?;
    let json = serde_json::to_string_pretty(&result)?;
    let mut files: Vec<AtomicFile> = Vec::new();
    if let Some(dir) = &args.out {
        files.extend(files::write(dir, &study, &result, &json)?);
    }
    if let Some(f) = tuned_model_file(args, &study, &result.tuned_values())? {
        files.push(f);
    }
    let paths: Vec<String> = files
        .iter()
        .map(|f| f.path().display().to_string())
        .collect();
    commit_all(files)?;
    if args.json {
        println!("{json}");
    } else {
        print!("{}", render(&result, &paths));
    }
    std::io::stdout().flush()?;
    Ok(match result.status {
        TuneStatus::Met => Outcome::Done,
        TuneStatus::Unmet => Outcome::Unmet,
    })
}

/// The library's option names as the CLI's flags.
fn named(e: beatlab::Error) -> anyhow::Error {
    let flag = match &e {
        beatlab::Error::Options(beatlab::error::OptionError::Invalid { option, .. }) => {
            match *option {
                "vary" => Some("--vary"),
                "targets" => Some("--target"),
                _ => None,
            }
        }
        _ => None,
    };
    match (flag, e) {
        (
            Some(flag),
            beatlab::Error::Options(beatlab::error::OptionError::Invalid { cause, .. }),
        ) => anyhow::Error::new(*cause).context(flag),
        (_, e) => anyhow::Error::new(e),
    }
}

fn render(r: &TuneResult, paths: &[String]) -> String {
    let mut out = String::new();
    let verdict = match r.status {
        TuneStatus::Met => "met".to_string(),
        TuneStatus::Unmet => "NOT met within the bounds: the closest achievable point".to_string(),
    };
    let _ = writeln!(
        out,
        "tune {}: {} target{}, {} varied parameter{} — {verdict}",
        r.model,
        r.targets.len(),
        plural(r.targets.len()),
        r.varied.len(),
        plural(r.varied.len()),
    );
    point(&mut out, r, &r.answer);
    let _ = writeln!(
        out,
        "  checked by an independent modes run: max relative error {} (limit {})",
        g(r.answer.max_relative_error, 3),
        g(beatlab::facade::VERIFY_TOLERANCE, 3)
    );
    let _ = writeln!(
        out,
        "  {} start{}, {} evaluations, stopped: {}",
        r.starts,
        plural(r.starts),
        r.evaluations,
        serde_json::to_value(r.stop)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default()
    );
    match (r.solution_set_dimension, &r.curve) {
        (0, _) => {}
        (_, Some(_)) => {
            let _ = writeln!(
                out,
                "  the solutions form a curve: the answer is its point of least change"
            );
        }
        (d, None) => {
            let _ = writeln!(
                out,
                "  the solutions form a set of dimension {d}: the answer is its point of least change (no curve traced)"
            );
        }
    }
    if r.answer.least_change == LeastChange::NotReached {
        let _ = writeln!(
            out,
            "  the projection to the point of least change did not converge: the answer meets the targets but is not shown to be the nearest solution"
        );
    }
    if r.solutions.len() > 1 {
        let _ = writeln!(
            out,
            "  {} distinct solutions, nearest the start first:",
            r.solutions.len()
        );
        for (k, s) in r.solutions.iter().enumerate() {
            let _ = writeln!(
                out,
                "    {}  {}  change {}",
                k + 1,
                values(s),
                g(s.change_log, 4)
            );
        }
    }
    if let Some(c) = &r.curve {
        let end = |e: &beatlab::facade::CurveEnd| match (&e.parameter, e.bound) {
            (Some(p), Some(b)) => format!("{p} at its {b} bound"),
            _ => e.reason.to_string(),
        };
        let _ = writeln!(
            out,
            "  solution curve: {} points, every one meeting the targets; ends: {}; {}",
            c.points.len(),
            end(&c.ends[0]),
            end(&c.ends[1])
        );
    }
    for p in paths {
        let _ = writeln!(out, "wrote {p}");
    }
    out
}

fn point(out: &mut String, r: &TuneResult, p: &TunedPoint) {
    for v in &r.varied {
        let value = p.parameters_si[&v.name];
        let _ = writeln!(
            out,
            "  {:<8} {} → {} SI   (bounds {} … {})",
            v.name,
            g(r.start_si[&v.name], 6),
            g(value, 10),
            g(v.lower_si, 6),
            g(v.upper_si, 6)
        );
    }
    for (t, target) in p.targets.iter().zip(&r.targets) {
        // The achieved value in SI, with its unit (the target may be
        // written in another: 180 rpm is achieved as 3 Hz).
        let unit = target.kind.unit();
        let achieved = t.achieved_si.map_or_else(
            || "—".to_string(),
            |a| {
                if unit.is_empty() {
                    g(a, 10)
                } else {
                    format!("{} {unit}", g(a, 10))
                }
            },
        );
        let _ = writeln!(
            out,
            "  target {:<22} achieved {:<14} relative error {:<9} {}",
            t.target,
            achieved,
            g(t.relative_error, 3),
            if t.met { "met" } else { "NOT met" }
        );
    }
    let f: Vec<String> = p.frequencies_hz.iter().take(8).map(|f| g(*f, 8)).collect();
    let more = if p.frequencies_hz.len() > 8 {
        ", …"
    } else {
        ""
    };
    let _ = writeln!(
        out,
        "  f = [{}{more}] Hz, T_b = {} s, change ‖Δ ln p‖ = {}",
        f.join(", "),
        p.beat_period_s.map_or_else(|| "—".to_string(), |t| g(t, 8)),
        g(p.change_log, 4)
    );
    for b in &p.active_bounds {
        let _ = writeln!(
            out,
            "  active bound: {} at its {} bound {}",
            b.parameter,
            b.bound,
            g(b.value_si, 6)
        );
    }
}

fn values(p: &TunedPoint) -> String {
    p.parameters_si
        .iter()
        .map(|(k, v)| format!("{k} = {}", g(*v, 8)))
        .collect::<Vec<_>>()
        .join(", ")
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}
