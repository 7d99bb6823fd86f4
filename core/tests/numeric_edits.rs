//! Numeric edits of the shipped scenarios (DESIGN §5): every number of every
//! file in `assets/scenarios/` — scalars and array entries alike — replaced
//! by arbitrary values (hostile ones: 0, −0, NaN, ±inf, subnormals, 1e±300;
//! the original scaled by powers of ten; any bit pattern), one to three at a
//! time. `Scenario::from_toml` must never panic, and on every scenario it
//! accepts, the quantities `mcone cone` and `mcone check` print at the start
//! pose — the grip that holds, the cones' edges and curved faces, the
//! gravity-free edges, the stick verdicts, grip intervals and outcomes of a
//! few twists — must be finite numbers, or be reported as errors whose
//! message shows no NaN or infinity. This is the class of input that once
//! printed "it needs at least NaN N of grip".

#![allow(clippy::unwrap_used)]

mod common;
use common::config;
use motioncone_core::outcome::{Contact, outcomes};
use motioncone_core::units::twist_direction_display;
use motioncone_core::{CurvedCone, MotionCone, Scenario, Twist, WrenchSet, grip_interval, sticks};
use proptest::prelude::*;
use std::path::Path;

/// The shipped scenarios as (name, TOML table).
fn shipped() -> Vec<(String, toml::Table)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenarios");
    let mut out: Vec<(String, toml::Table)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, text.parse::<toml::Table>().unwrap())
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

/// How many numbers `v` holds, arrays and tables included.
fn count(v: &toml::Value) -> usize {
    match v {
        toml::Value::Integer(_) | toml::Value::Float(_) => 1,
        toml::Value::Array(a) => a.iter().map(count).sum(),
        toml::Value::Table(t) => t.values().map(count).sum(),
        _ => 0,
    }
}

/// The `k`-th number of `v`, depth first in the order [`count`] counts.
fn nth(v: &mut toml::Value, k: usize) -> Option<&mut toml::Value> {
    match v {
        toml::Value::Integer(_) | toml::Value::Float(_) => (k == 0).then_some(v),
        toml::Value::Array(a) => nth_of(a.iter_mut(), k),
        toml::Value::Table(t) => nth_of(t.iter_mut().map(|(_, x)| x), k),
        _ => None,
    }
}

fn nth_of<'a>(items: impl Iterator<Item = &'a mut toml::Value>, mut k: usize) -> Option<&'a mut toml::Value> {
    for x in items {
        let n = count(x);
        if k < n {
            return nth(x, k);
        }
        k -= n;
    }
    None
}

/// How the `k`-th number is replaced.
#[derive(Debug, Clone)]
enum Edit {
    /// A value from the hostile list.
    Hostile(f64),
    /// The original times `10^p`.
    Scale(i32),
    /// The original, negated.
    Negate,
    /// Any bit pattern.
    Bits(u64),
}

const HOSTILE: &[f64] = &[
    0.0,
    -0.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MIN_POSITIVE,
    5e-324,
    1e-308,
    1e-300,
    1e-12,
    1e-6,
    1e300,
    -1e300,
    f64::MAX,
    1.0,
    -1.0,
];

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        prop::sample::select(HOSTILE).prop_map(Edit::Hostile),
        (-320i32..320).prop_map(Edit::Scale),
        Just(Edit::Negate),
        any::<u64>().prop_map(Edit::Bits),
    ]
}

fn apply(v: &mut toml::Value, e: &Edit) {
    let old = match v {
        toml::Value::Integer(i) => *i as f64,
        toml::Value::Float(x) => *x,
        _ => return,
    };
    let new = match *e {
        Edit::Hostile(x) => x,
        Edit::Scale(p) => old * 10f64.powi(p),
        Edit::Negate => -old,
        Edit::Bits(b) => f64::from_bits(b),
    };
    // An integer field (fingers) stays an integer where the value is one.
    *v = match v {
        toml::Value::Integer(_) if new.is_finite() && new.fract() == 0.0 && new.abs() < 9e18 => {
            toml::Value::Integer(new as i64)
        }
        _ => toml::Value::Float(new),
    };
}

/// `x` is a finite number.
fn finite(what: &str, x: f64) -> Result<(), TestCaseError> {
    prop_assert!(x.is_finite(), "{} = {}", what, x);
    Ok(())
}

fn finite3(what: &str, v: [f64; 3]) -> Result<(), TestCaseError> {
    for x in v {
        finite(what, x)?;
    }
    Ok(())
}

/// A reported error reads without NaN or infinity.
fn clean_message(what: &str, message: &str) -> Result<(), TestCaseError> {
    prop_assert!(
        !message.contains("NaN") && !message.contains("inf"),
        "{}: {}",
        what,
        message
    );
    Ok(())
}

/// What `mcone cone` and `mcone check` print for `s` at its start pose.
fn printed_quantities_are_finite(s: &Scenario) -> Result<(), TestCaseError> {
    let grasp = s.grasp_at(&s.task.start, s.grasp.force);
    finite("min_grip_to_hold", grasp.min_grip_to_hold())?;
    let length = s.object.characteristic_length();
    finite("characteristic_length", length)?;
    let set = WrenchSet::new(&grasp);
    prop_assert_eq!(
        set.is_some(),
        grasp.holds(),
        "a wrench set exists iff the grasp holds"
    );
    let twists = [
        Twist::new(0.01, 0.0, 0.0),
        Twist::new(-0.01, 0.0, 0.0),
        Twist::new(0.0, 0.01, 0.0),
        Twist::new(0.0, -0.01, 0.0),
        Twist::new(0.003, -0.002, 0.4),
        Twist::new(0.0, 0.0, -1.0),
    ];
    for p in &s.pushers {
        for g in p.friction_cone.generators() {
            finite3("generator", g.to_n_nmm())?;
        }
        if let Some(set) = &set {
            match MotionCone::polyhedral(set, &p.friction_cone) {
                Ok(c) => {
                    for e in c.edges() {
                        finite3("edge", twist_direction_display(*e, length))?;
                    }
                }
                Err(e) => clean_message("polyhedral cone", &e.to_string())?,
            }
            for face in CurvedCone::new(set, &p.friction_cone, 8).faces {
                for r in face {
                    finite3("curved ray", twist_direction_display(r.twist, length))?;
                }
            }
        }
        match MotionCone::for_grasp(&grasp.without_gravity(), &p.friction_cone) {
            Ok(c) => {
                for e in c.edges() {
                    finite3("gravity-free edge", twist_direction_display(*e, length))?;
                }
            }
            Err(e) => clean_message("gravity-free cone", &e.to_string())?,
        }
        let contact = Contact::new(p, s.object.com);
        for v in twists {
            let _ = sticks(&grasp, &p.friction_cone, v);
            if let Some(i) = grip_interval(&grasp, &p.friction_cone, v) {
                finite("grip interval min", i.min)?;
                if let Some(max) = i.max {
                    finite("grip interval max", max)?;
                }
            }
            for o in outcomes(&grasp, &contact, v) {
                finite3("outcome twist", o.twist.to_mm_deg())?;
                finite3("outcome force", o.force.to_n_nmm())?;
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(200))]

    #[test]
    fn numeric_edits_of_shipped_scenarios_are_refused_or_print_finite_numbers(
        file in any::<prop::sample::Index>(),
        edits in prop::collection::vec((any::<prop::sample::Index>(), edit()), 1..4),
    ) {
        let files = shipped();
        let (name, table) = &files[file.index(files.len())];
        let mut value = toml::Value::Table(table.clone());
        let n = count(&value);
        for (at, e) in &edits {
            apply(nth(&mut value, at.index(n)).unwrap(), e);
        }
        let text = toml::to_string(&value).unwrap();
        match Scenario::from_toml(&text, name) {
            Err(e) => {
                prop_assert_eq!(&e.file, name);
                prop_assert!(!e.field.is_empty() && !e.reason.is_empty(), "{:?}", e);
            }
            Ok(s) => printed_quantities_are_finite(&s)
                .map_err(|e| TestCaseError::fail(format!("{e}\nin the accepted scenario\n{text}")))?,
        }
    }
}
