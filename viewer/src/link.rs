//! Shareable state: what is on screen as one `key=value&…` string — the
//! browser's URL fragment (`index.html#scenario=…&grip=12`) and the desktop
//! viewer's `--view` argument are the same string.
//!
//! Two pure functions: [`parse`] reads a string into a [`LinkState`] (every
//! key optional) and a note per key it ignored, naming that key, so a
//! malformed link is shown as such and never fails; [`write()`] writes the
//! whole state back. Applying a `LinkState` to the app (loading the
//! scenario, the frictions it needs) is the app's (`app/links.rs`).
//!
//! Keys (display units, as the controls show them): `scenario` (the file
//! stem of a shipped scenario), `toml` (a whole scenario file, compressed:
//! `crate::link_toml`; written instead of `scenario` and the keys the file
//! itself carries when the scenario is not a shipped one as those keys can
//! set it), `tab` (`twist|wrench|plan`), `step` (1–5,
//! the wrench lesson's step), `grip` (N), `probe` (`vx,vz,w`: mm/s, mm/s,
//! deg/s), `pose` (`x,z,th`: mm, mm, deg), `frictions` (the finger's, then
//! each pusher's in file order), `gravity` (a plane name, optionally
//! `:angle` in degrees), `mass` (g), `patch` (the patch radius, mm),
//! `omega` (the slice's ωy, deg/s), `uncertainty` (the box's relative
//! half-widths of friction, grip and mass, `0.2,0,0.1`), `plan` (the plan
//! shown: `cones|baseline,seed,budget_ms,iterations[,robust][,certain]`, re-planned
//! on opening) and `tour` (the guided tour's step, 1-based; absent when no
//! tour runs).

use crate::assets::SCENARIOS;
use crate::document::Tab;
use crate::model::Settings;
use crate::scenes::LESSON_STEPS;
pub use crate::tables::stem;
use crate::tables::{PLANES, TOUR_STEPS};

/// What a link says; `None` where it says nothing (or what it said was
/// ignored, with a note).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LinkState {
    /// A shipped scenario's file stem (checked against [`SCENARIOS`]).
    pub scenario: Option<String>,
    /// A scenario file's TOML text carried whole, or why it could not be
    /// read (`crate::link_toml::decode`); checked when it is applied.
    pub toml: Option<Result<String, String>>,
    /// The tab shown.
    pub tab: Option<Tab>,
    /// The wrench lesson's step, 1-based.
    pub step: Option<usize>,
    /// Grip force per finger (N).
    pub grip: Option<f64>,
    /// Probe twist: Vx mm/s, Vz mm/s, ωy deg/s.
    pub probe: Option<[f64; 3]>,
    /// Configuration: X mm, Z mm, θ deg.
    pub pose: Option<[f64; 3]>,
    /// The finger's friction, then each pusher's (the count is checked
    /// against the scenario when the link is applied).
    pub frictions: Option<Vec<f64>>,
    /// A gravity plane of [`PLANES`] and, optionally, its angle (deg).
    pub gravity: Option<(String, Option<f64>)>,
    /// The object's mass (g).
    pub mass: Option<f64>,
    /// The finger patch radius (mm).
    pub patch: Option<f64>,
    /// The 2D slice's ωy (deg/s).
    pub omega: Option<f64>,
    /// The guided tour's step, 1-based (`crate::tour`).
    pub tour: Option<usize>,
    /// The parameter box's relative half-widths: friction, grip, mass
    /// (DESIGN §5.8), each in `[0, 0.9]`.
    pub uncertainty: Option<[f64; 3]>,
    /// The plan shown, to re-plan it exactly.
    pub plan: Option<PlanLink>,
}

/// A plan as a link carries it: what re-plans it deterministically. The
/// planner stops at the first plan found, so the seed and the run's
/// iteration count reproduce it whatever the clock does; the budget is kept
/// as the time limit of the re-run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PlanLink {
    /// The rejection-check baseline instead of motion cones.
    pub baseline: bool,
    /// The planner's seed.
    pub seed: u64,
    /// The time budget (ms).
    pub budget_ms: u64,
    /// Iterations the run took.
    pub iterations: usize,
    /// Planned robustly over the box.
    pub robust: bool,
    /// Planned with certain pushes only.
    pub certain: bool,
}

impl PlanLink {
    /// `cones|baseline,SEED,BUDGET_MS,ITERATIONS[,robust][,certain]`.
    fn write(&self) -> String {
        format!(
            "{},{},{},{}{}{}",
            if self.baseline { "baseline" } else { "cones" },
            self.seed,
            self.budget_ms,
            self.iterations,
            if self.robust { ",robust" } else { "" },
            if self.certain { ",certain" } else { "" }
        )
    }

    fn parse(text: &str) -> Result<Self, String> {
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        let whole = |t: &str, what: &str| {
            t.parse::<u64>()
                .map_err(|_| format!("{what} {t:?} is not a whole number"))
        };
        let (planner, seed, budget, iterations, rest) = match parts.as_slice() {
            [p, s, b, i, rest @ ..] => (*p, *s, *b, *i, rest),
            _ => return Err("write planner,seed,budget_ms,iterations[,robust][,certain]".into()),
        };
        let baseline = match planner {
            "cones" => false,
            "baseline" => true,
            _ => return Err(format!("{planner:?} is not cones or baseline")),
        };
        let (robust, certain) = match rest {
            [] => (false, false),
            ["robust"] => (true, false),
            ["certain"] => (false, true),
            ["robust", "certain"] => (true, true),
            _ => {
                return Err(format!(
                    "{:?} is not robust, certain or robust,certain",
                    rest.join(",")
                ));
            }
        };
        let budget_ms = whole(budget, "budget")?;
        let iterations = whole(iterations, "iterations")?;
        if !(10..=60_000).contains(&budget_ms) || iterations > 1_000_000 {
            return Err("budget is 10–60000 ms, iterations at most 1000000".into());
        }
        Ok(Self {
            baseline,
            seed: whole(seed, "seed")?,
            budget_ms,
            iterations: iterations as usize,
            robust,
            certain,
        })
    }
}

impl LinkState {
    /// The tour step, when the link names it and nothing else.
    pub fn tour_only(&self) -> Option<usize> {
        let rest = Self {
            tour: None,
            ..self.clone()
        };
        if rest == Self::default() { self.tour } else { None }
    }
}

/// The keys [`write()`] writes, in its order (`tour` only during a tour,
/// `uncertainty` only with a box, `plan` only with a plan shown).
pub const KEYS: [&str; 15] = [
    "scenario",
    "toml",
    "tab",
    "step",
    "grip",
    "probe",
    "pose",
    "frictions",
    "gravity",
    "mass",
    "patch",
    "omega",
    "uncertainty",
    "plan",
    "tour",
];

/// The link's name of a tab.
pub fn tab_name(tab: Tab) -> &'static str {
    match tab {
        Tab::TwistSpace => "twist",
        Tab::WrenchSpace => "wrench",
        Tab::Plan => "plan",
    }
}

/// A finite number.
fn number(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("{text:?} is not a number")),
    }
}

/// Exactly `n` comma-separated numbers.
fn numbers(text: &str, n: Option<usize>) -> Result<Vec<f64>, String> {
    let v = text.split(',').map(number).collect::<Result<Vec<_>, _>>()?;
    match n {
        Some(n) if v.len() != n => Err(format!("{} values, it takes {n}", v.len())),
        _ => Ok(v),
    }
}

fn three(text: &str) -> Result<[f64; 3], String> {
    let v = numbers(text, Some(3))?;
    Ok([v[0], v[1], v[2]])
}

fn positive(text: &str) -> Result<f64, String> {
    let v = number(text)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{v} is not positive"))
    }
}

/// Decode `%XX` escapes and `+` (a browser may escape what was typed).
fn unescape(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match bytes[i] {
            b'%' if i + 2 < bytes.len() => {
                if let (Some(h), Some(l)) = (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                    out.push((h * 16 + l) as u8);
                    i += 3;
                    continue;
                }
                out.push(b'%');
            }
            b'+' => out.push(b' '),
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Read a link (`#` and a leading `?` or `motioncone --view` quoting are
/// not part of it; a leading `#` is skipped). Every key that is unknown,
/// repeated or malformed is left out of the state and named in a note.
pub fn parse(fragment: &str) -> (LinkState, Vec<String>) {
    let mut s = LinkState::default();
    let mut notes = Vec::new();
    let text = fragment.trim().trim_start_matches('#');
    let mut seen: Vec<String> = Vec::new();
    for part in text.split('&').filter(|p| !p.trim().is_empty()) {
        let part = unescape(part);
        let Some((key, value)) = part.split_once('=') else {
            notes.push(format!("ignored `{}`: no value (write key=value)", part.trim()));
            continue;
        };
        let (key, value) = (key.trim(), value.trim());
        if seen.iter().any(|k| k == key) {
            notes.push(format!("ignored `{key}`: given twice, the first is used"));
            continue;
        }
        seen.push(key.to_string());
        let result: Result<(), String> = match key {
            "scenario" => {
                if SCENARIOS.iter().any(|(n, _)| stem(n) == value) {
                    s.scenario = Some(value.to_string());
                    Ok(())
                } else {
                    let known: Vec<&str> = SCENARIOS.iter().map(|(n, _)| stem(n)).collect();
                    Err(format!(
                        "no shipped scenario {value:?} (one of {})",
                        known.join(", ")
                    ))
                }
            }
            "toml" => {
                s.toml = Some(crate::link_toml::decode(value));
                Ok(())
            }
            "tab" => match value {
                "twist" => Ok(Tab::TwistSpace),
                "wrench" => Ok(Tab::WrenchSpace),
                "plan" => Ok(Tab::Plan),
                _ => Err(format!("{value:?} is not twist, wrench or plan")),
            }
            .map(|t| s.tab = Some(t)),
            "step" => match value.parse::<usize>() {
                Ok(k) if (1..=LESSON_STEPS).contains(&k) => {
                    s.step = Some(k);
                    Ok(())
                }
                _ => Err(format!("{value:?} is not a step 1–{LESSON_STEPS}")),
            },
            "grip" => positive(value).map(|v| s.grip = Some(v)),
            "probe" => three(value).map(|v| s.probe = Some(v)),
            "pose" => three(value).map(|v| s.pose = Some(v)),
            "frictions" => numbers(value, None).and_then(|v| {
                if v.iter().any(|&f| f < 0.0) {
                    return Err("a friction coefficient is negative".into());
                }
                s.frictions = Some(v);
                Ok(())
            }),
            "gravity" => {
                let (plane, angle) = match value.split_once(':') {
                    Some((p, a)) => (p, Some(a)),
                    None => (value, None),
                };
                let angle = angle.map(number).transpose().and_then(|a| match a {
                    Some(a) if !(0.0..=90.0).contains(&a) => Err(format!("angle {a} is not 0–90°")),
                    a => Ok(a),
                });
                match angle {
                    _ if !PLANES.iter().any(|(n, _)| *n == plane) => {
                        let names: Vec<&str> = PLANES.iter().map(|(n, _)| *n).collect();
                        Err(format!("{plane:?} is not a plane ({})", names.join(", ")))
                    }
                    Ok(a) => {
                        s.gravity = Some((plane.to_string(), a));
                        Ok(())
                    }
                    Err(e) => Err(e),
                }
            }
            "mass" => positive(value).map(|v| s.mass = Some(v)),
            "patch" => positive(value).map(|v| s.patch = Some(v)),
            "omega" => number(value).map(|v| s.omega = Some(v)),
            "uncertainty" => numbers(value, Some(3)).and_then(|v| {
                if v.iter().any(|h| !(0.0..=0.9).contains(h)) {
                    return Err("a half-width is not 0–0.9".into());
                }
                s.uncertainty = Some([v[0], v[1], v[2]]);
                Ok(())
            }),
            "plan" => PlanLink::parse(value).map(|p| s.plan = Some(p)),
            "tour" => match value.parse::<usize>() {
                Ok(k) if (1..=TOUR_STEPS).contains(&k) => {
                    s.tour = Some(k);
                    Ok(())
                }
                _ => Err(format!("{value:?} is not a tour step 1–{TOUR_STEPS}")),
            },
            _ => Err(format!("unknown key (the keys are {})", KEYS.join(", "))),
        };
        if let Err(why) = result {
            notes.push(format!("ignored `{key}`: {why}"));
        }
    }
    (s, notes)
}

/// A number as a link writes it: at most three decimals, no trailing zeros.
pub fn num(v: f64) -> String {
    let t = format!("{v:.3}");
    let t = t.trim_end_matches('0').trim_end_matches('.');
    match t {
        "-0" | "" => "0".into(),
        t => t.to_string(),
    }
}

fn list(v: &[f64]) -> String {
    v.iter().map(|&x| num(x)).collect::<Vec<_>>().join(",")
}

/// The whole state as a link: every key of [`KEYS`], in that order;
/// `uncertainty` only when the scenario has a box, `plan` only with a plan
/// shown, `tour` only when a tour runs (`tour` is its step).
pub fn write(
    settings: &Settings,
    tab: Tab,
    step: usize,
    plan: Option<PlanLink>,
    tour: Option<usize>,
) -> String {
    let file = &settings.file;
    let mut frictions = vec![file.grasp.friction];
    frictions.extend(file.pusher.iter().map(|p| p.friction));
    let gravity = file.gravity.as_ref();
    let plane = gravity.and_then(|g| g.plane.as_deref()).unwrap_or("vertical");
    let gravity = match gravity.and_then(|g| g.angle) {
        Some(a) => format!("{plane}:{}", num(a)),
        None => plane.to_string(),
    };
    let uncertainty = file.uncertainty.map(|u| {
        let h = [u.friction, u.grip, u.mass].map(|h| h.unwrap_or(0.0));
        ("uncertainty", list(&h))
    });
    // A shipped scenario by name with the keys its controls change; any
    // other as its file, which carries those itself.
    let shipped = crate::link_toml::shipped_name(settings);
    let (scenario, keyed) = match shipped {
        Some(name) => (("scenario", name.to_string()), true),
        None => (
            ("toml", crate::link_toml::encode(&settings.to_file().to_toml())),
            false,
        ),
    };
    let view = [("tab", tab_name(tab).to_string()), ("step", step.to_string())];
    let controls = [
        ("grip", num(settings.grip)),
        ("probe", list(&settings.probe)),
        ("pose", list(&settings.pose)),
        ("frictions", list(&frictions)),
        ("gravity", gravity),
        ("mass", num(file.object.mass)),
        ("patch", num(file.grasp.patch_radius)),
        ("omega", num(settings.slice_omega)),
    ];
    let in_file = ["grip", "frictions", "gravity", "mass", "patch"];
    std::iter::once(scenario)
        .chain(view)
        .chain(
            controls
                .into_iter()
                .filter(|(k, _)| keyed || !in_file.contains(k)),
        )
        .chain(uncertainty.filter(|_| keyed))
        .chain(plan.map(|p| ("plan", p.write())))
        .chain(tour.map(|k| ("tour", k.to_string())))
        .map(|(k, v)| format!("{k}={v}"))
        .collect::<Vec<_>>()
        .join("&")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings() -> Settings {
        let (name, text) = SCENARIOS[0];
        Settings::from_toml(text, name).expect("loads")
    }

    #[test]
    fn every_key_is_read() {
        let (s, notes) = parse(
            "#scenario=square-offset-low-friction&tab=wrench&step=3&grip=12&probe=1,-2.5,3&pose=0.5,1,-10\
             &frictions=0.4,0.3,0.2,0.1&gravity=tilted:20&mass=50&patch=4&omega=-5&uncertainty=0.2,0,0.1\
             &plan=cones,3,500,40&tour=2",
        );
        assert!(notes.is_empty(), "{notes:?}");
        assert_eq!(
            s,
            LinkState {
                scenario: Some("square-offset-low-friction".into()),
                toml: None,
                tab: Some(Tab::WrenchSpace),
                step: Some(3),
                grip: Some(12.0),
                probe: Some([1.0, -2.5, 3.0]),
                pose: Some([0.5, 1.0, -10.0]),
                frictions: Some(vec![0.4, 0.3, 0.2, 0.1]),
                gravity: Some(("tilted".into(), Some(20.0))),
                mass: Some(50.0),
                patch: Some(4.0),
                omega: Some(-5.0),
                tour: Some(2),
                uncertainty: Some([0.2, 0.0, 0.1]),
                plan: Some(PlanLink {
                    baseline: false,
                    seed: 3,
                    budget_ms: 500,
                    iterations: 40,
                    robust: false,
                    certain: false,
                }),
            }
        );
        let (g, notes) = parse("gravity=horizontal&tab=plan&tab=twist");
        assert_eq!(g.gravity, Some(("horizontal".into(), None)));
        assert_eq!(g.tab, Some(Tab::Plan));
        assert_eq!(notes.len(), 1, "the repeated tab is named: {notes:?}");
        assert!(notes[0].contains("`tab`"));
        assert_eq!(parse(""), (LinkState::default(), vec![]));
        assert_eq!(parse("grip=12%2E5").0.grip, Some(12.5), "escapes are decoded");
    }

    #[test]
    fn write_then_parse_round_trips_every_key() {
        let mut s = settings();
        s.grip = 12.345_678;
        s.probe = [1.5, -2.0, 0.25];
        s.pose = [0.0, -1.0, 7.5];
        s.slice_omega = 3.0;
        crate::ui::controls::set_uncertainty(&mut s, 0.2, 0.0, 0.1);
        let plan = PlanLink {
            baseline: true,
            seed: 7,
            budget_ms: 1000,
            iterations: 143,
            robust: true,
            certain: true,
        };
        let link = write(&s, Tab::Plan, 4, Some(plan), Some(6));
        for key in KEYS.iter().filter(|k| **k != "toml") {
            assert!(link.contains(&format!("{key}=")), "{key} in {link}");
        }
        let (l, notes) = parse(&link);
        assert!(notes.is_empty(), "{link}: {notes:?}");
        assert_eq!(l.scenario.as_deref(), Some("t-shape-regrasp"));
        assert_eq!((l.tab, l.step), (Some(Tab::Plan), Some(4)));
        assert_eq!(l.grip, Some(12.346), "three decimals");
        assert_eq!(l.probe, Some(s.probe));
        assert_eq!(l.pose, Some(s.pose));
        assert_eq!(l.omega, Some(3.0));
        assert_eq!(l.tour, Some(6));
        assert_eq!(l.uncertainty, Some([0.2, 0.0, 0.1]));
        assert_eq!(l.plan, Some(plan));
        let no_box = settings();
        let plain = write(&no_box, Tab::Plan, 4, None, None);
        for key in ["tour=", "plan=", "uncertainty="] {
            assert!(!plain.contains(key), "no {key} without its state: {plain}");
        }
        assert_eq!(parse(&plain).0.tour, None);
        assert_eq!(
            parse("plan=cones,0,1000,12").0.plan.map(|p| p.baseline),
            Some(false)
        );
        let mut f = vec![s.file.grasp.friction];
        f.extend(s.file.pusher.iter().map(|p| p.friction));
        assert_eq!(l.frictions, Some(f));
        assert_eq!(l.gravity.map(|g| g.0), Some("vertical".into()));
        assert_eq!(l.mass, Some(s.file.object.mass));
        assert_eq!(l.patch, Some(s.file.grasp.patch_radius));
        assert_eq!(num(-0.0001), "0");
        assert_eq!(num(25.0), "25");
    }

    #[test]
    fn a_scenario_not_shipped_travels_whole_and_reads_back_the_same() {
        let mut s = settings();
        s.source = "my-bracket.toml".into();
        s.grip = 12.345_678;
        s.file.pusher[0].friction = 0.123_456;
        s.pose = [1.0, 2.0, 3.0];
        let link = write(&s, Tab::WrenchSpace, 2, None, None);
        assert!(link.starts_with("toml="), "{link}");
        for key in ["scenario=", "grip=", "frictions=", "mass=", "patch=", "gravity="] {
            assert!(!link.contains(key), "the file carries {key}: {link}");
        }
        let (l, notes) = parse(&link);
        assert!(notes.is_empty(), "{notes:?}");
        let text = l.toml.expect("toml").expect("decodes");
        let back = Settings::from_toml(&text, "link").expect("valid");
        assert_eq!(
            back.file,
            s.to_file(),
            "exact, not rounded to the link's 3 decimals"
        );
        assert!((back.grip - 12.345_678).abs() < 1e-12, "{}", back.grip);
        assert_eq!(
            (l.tab, l.step, l.pose),
            (Some(Tab::WrenchSpace), Some(2), Some(s.pose))
        );
        // A bad value is kept as its reason, for the app to show as the file's.
        let (bad, notes) = parse("toml=!!");
        assert!(notes.is_empty());
        assert!(
            bad.toml
                .expect("given")
                .expect_err("bad")
                .starts_with("not base64url")
        );
    }

    #[test]
    fn each_malformed_key_is_ignored_and_named() {
        let cases = [
            ("grip=abc", "grip"),
            ("grip=-3", "grip"),
            ("tab=sideways", "tab"),
            ("step=9", "step"),
            ("step=two", "step"),
            ("probe=1,2", "probe"),
            ("pose=1,x,3", "pose"),
            ("frictions=0.3,-1", "frictions"),
            ("uncertainty=0.2,0", "uncertainty"),
            ("uncertainty=0.2,0,1.5", "uncertainty"),
            ("plan=cones,0,1000", "plan"),
            ("plan=fast,0,1000,12", "plan"),
            ("plan=cones,-1,1000,12", "plan"),
            ("plan=cones,0,1000,12,quick", "plan"),
            ("plan=cones,0,5,12", "plan"),
            ("gravity=sideways", "gravity"),
            ("gravity=tilted:120", "gravity"),
            ("mass=0", "mass"),
            ("patch=", "patch"),
            ("omega=NaN", "omega"),
            ("tour=0", "tour"),
            ("tour=99", "tour"),
            ("tour=first", "tour"),
            ("colour=red", "colour"),
            ("grip", "grip"),
        ];
        for (link, key) in cases {
            let (s, notes) = parse(link);
            assert_eq!(s, LinkState::default(), "{link} is ignored");
            assert_eq!(notes.len(), 1, "{link}: {notes:?}");
            assert!(notes[0].contains(&format!("`{key}`")), "{link}: {notes:?}");
        }
        // The good keys of a partly malformed link still apply.
        let (s, notes) = parse("grip=abc&tab=wrench&probe=1,2");
        assert_eq!(s.tab, Some(Tab::WrenchSpace));
        assert_eq!(notes.len(), 2, "{notes:?}");
    }

    #[test]
    fn an_unknown_scenario_is_named() {
        let (s, notes) = parse("scenario=no-such-thing&grip=5");
        assert_eq!((s.scenario, s.grip), (None, Some(5.0)));
        assert!(
            notes.len() == 1 && notes[0].contains("`scenario`") && notes[0].contains("no-such-thing"),
            "{notes:?}"
        );
        assert!(
            notes[0].contains("rect-regrasp"),
            "the note lists the shipped ones"
        );
        assert_eq!(stem("assets/scenarios/rect-regrasp.toml"), "rect-regrasp");
    }
}
