//! `POST /api/update`: several analyses of one state in one request — what
//! a slider move of the page asks (one request and one answer a move instead
//! of six; bench/README.md, "Explorer").
//!
//! Body: `set` (the overrides, applied once for every member) and one member
//! per analysis wanted, each the body its single route takes without `set`:
//! `modes` (`{}`), `simulate`, `sweep`, `map`, `frf`, `tune` (e.g.
//! `{"set": {"c2": "2100 N/m"}, "modes": {}, "map": {"x": "c1=…", "y":
//! "c3=…"}}`). The page asks the members of the figures on screen.
//!
//! Answer: a JSON object with the members asked, in the order above, each
//! the bytes its single route answers for the body `{"set": …, …member}`
//! (its errors included: a bound is 400, a value the library refuses 422,
//! as `{"error", "status"}`), so `modes` is byte for byte `beatlab modes
//! --json`. The header `X-Beatlab-Parts` gives each member's place in the
//! body as `NAME=OFFSET+LENGTH` (bytes), comma-separated, so that a reader
//! can take one member's text without parsing the others (the page keeps
//! the number texts of `modes` for its table).
//!
//! Refused whole (400): a body that is not a JSON object, an unknown
//! member, a member that is not of its route's shape (the message names
//! `member.field`), a member with its own `set`, no member; and `set` as
//! the single routes refuse it (400 above [`Limits::max_parameters`], 422
//! for a value the library refuses).
//!
//! The members run at once, in the request's one analysis permit, on the
//! library's thread pool (rayon): the request's thread hands the whole
//! update to one pool thread (`rayon::scope`), which spawns every member
//! but one as a task and runs that one itself. They start in the order
//! tune, map, sweep, frf, modes, simulate, the last of those asked run by
//! the scope's own thread: the members with the library's parallel loops
//! are spawned first, so that the other pool thread takes them first
//! (it steals the oldest task), and the scope's thread finds its own
//! member's parallel loops on its own deque, not behind the spawned members
//! in the pool's queue, as a loop started from outside the pool was (the
//! request's thread then idled until a pool thread was free: simulate took
//! 1.8–1.9 ms of a 2.8–3.3 ms update over curl, 0.9 ms of 2.3 ms from the
//! pool; bench/README.md, "A slider move's server half"). One member alone
//! runs on the request's thread (no hand-off). A member's serial work (its
//! JSON, simulate, tune's merge) fills what the others leave idle. A
//! member's bytes do not depend on which thread ran it, nor the answer's
//! order on the order they ran.
//! The header `Server-Timing: analyses;dur=MS, modes;dur=MS, …` says how
//! long the server took, body read to the answer assembled (the analyses
//! and their JSON), and each member within it (ms; members overlap).

use super::{frf, map, modes, parse, simulate, study_with, sweep, tune, ApiError, ApiResult};
use super::{Overrides, SetOnly};
use crate::limits::Limits;
use crate::reply::{content_type, Reply};
use beatlab::Study;
use serde::de::DeserializeOwned;
use serde::Deserialize;
use serde_json::value::RawValue;
use std::time::Instant;

/// The header that locates each member in the answer.
pub const PARTS_HEADER: &str = "X-Beatlab-Parts";

/// The members, in the order of the answer.
pub const MEMBERS: [&str; 6] = ["modes", "simulate", "sweep", "map", "frf", "tune"];

/// The body of `POST /api/update` (module doc): the members unparsed.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct UpdateRequest {
    #[serde(default)]
    set: Overrides,
    modes: Option<Box<RawValue>>,
    simulate: Option<Box<RawValue>>,
    sweep: Option<Box<RawValue>>,
    map: Option<Box<RawValue>>,
    frf: Option<Box<RawValue>>,
    tune: Option<Box<RawValue>>,
}

/// One member, parsed into its route's request.
#[derive(Debug)]
enum Member {
    Modes,
    Simulate(simulate::SimulateRequest),
    Sweep(sweep::SweepRequest),
    Map(map::MapRequest),
    Frf(frf::FrfRequest),
    Tune(tune::TuneRequest),
}

impl Member {
    /// The order in which the members start (module doc): the library's
    /// parallel loops first, the request thread's own member last.
    fn pool_rank(&self) -> u8 {
        match self {
            Self::Tune(_) => 0,
            Self::Map(_) => 1,
            Self::Sweep(_) => 2,
            Self::Frf(_) => 3,
            Self::Modes => 4,
            Self::Simulate(_) => 5,
        }
    }

    /// Runs the member's analysis on `study` as its route does.
    fn run(self, study: &Study, limits: &Limits) -> ApiResult {
        match self {
            Self::Modes => modes::run(study),
            Self::Simulate(r) => simulate::run(study, r, limits),
            Self::Sweep(r) => sweep::run(study, &r, limits),
            Self::Map(r) => map::run(study, &r, limits),
            Self::Frf(r) => frf::run(study, &r, limits),
            Self::Tune(r) => tune::run(study, r, limits),
        }
    }
}

/// `raw` as the request of member `name`, refusing its own `set`.
fn member<T: DeserializeOwned>(
    name: &str,
    raw: &RawValue,
    set: impl Fn(&T) -> &Overrides,
) -> Result<T, ApiError> {
    let request: T =
        parse(raw.get().as_bytes()).map_err(|e| ApiError::bad(format!("{name}: {}", e.message)))?;
    if !set(&request).is_empty() {
        return Err(ApiError::bad(format!(
            "{name}.set: the overrides are the update's own \"set\", for every member"
        )));
    }
    Ok(request)
}

/// The members of `r` in answer order, parsed.
fn members(r: &UpdateRequest) -> Result<Vec<(&'static str, Member)>, ApiError> {
    let mut out = Vec::new();
    if let Some(raw) = &r.modes {
        member::<SetOnly>("modes", raw, |q| &q.set)?;
        out.push(("modes", Member::Modes));
    }
    if let Some(raw) = &r.simulate {
        out.push((
            "simulate",
            Member::Simulate(member("simulate", raw, |q: &simulate::SimulateRequest| {
                &q.set
            })?),
        ));
    }
    if let Some(raw) = &r.sweep {
        out.push((
            "sweep",
            Member::Sweep(member("sweep", raw, |q: &sweep::SweepRequest| &q.set)?),
        ));
    }
    if let Some(raw) = &r.map {
        out.push((
            "map",
            Member::Map(member("map", raw, |q: &map::MapRequest| &q.set)?),
        ));
    }
    if let Some(raw) = &r.frf {
        out.push((
            "frf",
            Member::Frf(member("frf", raw, |q: &frf::FrfRequest| &q.set)?),
        ));
    }
    if let Some(raw) = &r.tune {
        out.push((
            "tune",
            Member::Tune(member("tune", raw, |q: &tune::TuneRequest| &q.set)?),
        ));
    }
    if out.is_empty() {
        return Err(ApiError::bad(format!(
            "the update asks no analysis: give at least one of {}",
            MEMBERS.join(", ")
        )));
    }
    Ok(out)
}

/// The answer of `POST /api/update`, its members run at once.
///
/// # Errors
/// The body's (400) and its `set`'s (400, 422); a member's own refusal is
/// its part of the answer, not an error of the update.
pub fn answer(base: &Study, body: &[u8], limits: &Limits) -> ApiResult {
    let begun = Instant::now();
    let request: UpdateRequest = parse(body)?;
    let jobs = members(&request)?;
    let study = study_with(base, &request.set, limits)?;
    let names: Vec<&'static str> = jobs.iter().map(|(n, _)| *n).collect();
    let replies = run_all(jobs, &study, limits);
    let (replies, times): (Vec<Reply>, Vec<f64>) = replies.into_iter().unzip();
    let reply = assemble(&names, &replies);
    let ms = begun.elapsed().as_secs_f64() * 1e3;
    let timing: Vec<String> = std::iter::once(format!("analyses;dur={ms:.2}"))
        .chain(
            names
                .iter()
                .zip(&times)
                .map(|(n, t)| format!("{n};dur={t:.2}")),
        )
        .collect();
    Ok(reply.with_header("Server-Timing", timing.join(", ")))
}

/// Each member's reply and its time (ms), in answer order: on one pool
/// thread, which runs the member of the highest [`Member::pool_rank`]
/// itself while the others are tasks spawned by rank (module doc); one
/// member alone on this thread.
fn run_all(jobs: Vec<(&'static str, Member)>, study: &Study, limits: &Limits) -> Vec<(Reply, f64)> {
    let timed = |job: Member| {
        let t = Instant::now();
        let reply = job.run(study, limits).unwrap_or_else(|e| e.reply());
        (reply, t.elapsed().as_secs_f64() * 1e3)
    };
    let mut out: Vec<Option<(Reply, f64)>> = jobs.iter().map(|_| None).collect();
    let mut order: Vec<(&mut Option<(Reply, f64)>, Member)> = out
        .iter_mut()
        .zip(jobs.into_iter().map(|(_, job)| job))
        .collect();
    order.sort_by_key(|(_, job)| job.pool_rank());
    let (own, own_job) = order
        .pop()
        .expect("members() refuses an update without one");
    if order.is_empty() {
        *own = Some(timed(own_job));
    } else {
        // `rayon::scope` called from outside the pool runs on a pool
        // thread: the own member's parallel loops go to that thread's
        // deque, not behind the spawned members in the pool's queue.
        rayon::scope(|scope| {
            for (slot, job) in order {
                scope.spawn(move |_| *slot = Some(timed(job)));
            }
            *own = Some(timed(own_job));
        });
    }
    out.into_iter()
        .map(|r| r.expect("every task ran"))
        .collect()
}

/// The answer's body `{"NAME":<reply bytes>,…}` and its [`PARTS_HEADER`].
fn assemble(names: &[&str], replies: &[Reply]) -> Reply {
    let size: usize = replies.iter().map(|r| r.body.len() + 16).sum();
    let mut body = Vec::with_capacity(size + 2);
    let mut parts = Vec::with_capacity(names.len());
    body.push(b'{');
    for (k, (name, reply)) in names.iter().zip(replies).enumerate() {
        if k > 0 {
            body.push(b',');
        }
        body.extend_from_slice(format!("\"{name}\":").as_bytes());
        parts.push(format!("{name}={}+{}", body.len(), reply.body.len()));
        body.extend_from_slice(&reply.body);
    }
    body.extend_from_slice(b"}\n");
    Reply::ok(content_type::JSON, body).with_header(PARTS_HEADER, parts.join(","))
}
