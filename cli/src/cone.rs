//! `mcone cone`: every pusher's polyhedral cone (edges, facets), its curved
//! exact boundary, the gravity-free cone, and whether the grasp holds.

use crate::Invalid;
use crate::args::ConeArgs;
use crate::output::{BoxDoc, Setup, describe_box_of, fmt_force, fmt3, on_table, print_json, table_sentence};
use motioncone_core::units::{twist_direction_display, wrench_to_display};
use motioncone_core::validation_report::{UNITS, Units};
use motioncone_core::{
    CurvedCone, Grasp, MotionCone, PusherShape, RobustCone, RobustScenario, Scenario, WrenchSet,
};
use serde::Serialize;

#[derive(Serialize)]
struct ConeDoc {
    units: Units,
    scenario: String,
    object: String,
    pose: [f64; 3],
    characteristic_length: f64,
    grip_force: f64,
    holds: bool,
    min_grip_to_hold: f64,
    /// What a parameter box adds, when one is set (DESIGN §3.7).
    #[serde(flatten)]
    robust: BoxDoc,
    pushers: Vec<PusherDoc>,
}

/// One pusher's robust cone (DESIGN §3.7).
#[derive(Serialize)]
struct RobustDoc {
    /// Whether the box holds the object; when not, `curved` is empty.
    holds: bool,
    /// Sampled boundary: the weak corner's faces (facet order), then the
    /// strong corner's, each keeping the rays inside the other corner's cone;
    /// scaled as `edges`.
    curved: Vec<Vec<[f64; 3]>>,
}

#[derive(Serialize)]
struct PusherDoc {
    name: String,
    kind: &'static str,
    friction: f64,
    generators: Vec<[f64; 3]>,
    /// Polyhedral edges, one per generator; empty when the grasp slips.
    edges: Vec<[f64; 3]>,
    /// Facets of the pusher's wrench cone (generator index pairs, cyclic);
    /// the curved faces follow them.
    facets: Vec<[usize; 2]>,
    curved: Vec<Vec<[f64; 3]>>,
    gravity_free_edges: Vec<[f64; 3]>,
    exact_convex: Option<bool>,
    /// Present whenever an uncertainty is set.
    #[serde(skip_serializing_if = "Option::is_none")]
    robust: Option<RobustDoc>,
}

/// Turning tolerance (a sine) below which the sampled boundary counts as convex.
const CONVEX_TOL: f64 = 1e-9;

pub fn run(a: &ConeArgs) -> Result<crate::Outcome, Invalid> {
    if a.samples < 2 {
        return Err(Invalid(format!(
            "--samples: need at least 2 rays per face, got {}",
            a.samples
        )));
    }
    if a.samples > 100_000 {
        return Err(Invalid(format!(
            "--samples: {} is more than 100000 rays per face",
            a.samples
        )));
    }
    let s = Setup::new(&a.common)?.with_uncertainty(a.uncertainty.as_deref())?;
    let grasp = s.scenario.grasp_at(&s.pose, s.grip);
    let robust = match s.scenario.uncertainty {
        Some(u) => Some(RobustScenario::new(&s.scenario, u)?),
        None => None,
    };
    let robust_grasp = robust.as_ref().map(|r| r.grasp_at(&s.pose, s.grip));
    let set = WrenchSet::new(&grasp);
    let free = grasp.without_gravity();
    let length = s.scenario.object.characteristic_length();
    let mut pushers = Vec::new();
    for (i, p) in s.scenario.pushers.iter().enumerate() {
        let robust_doc = robust.as_ref().zip(robust_grasp).map(|(r, g)| {
            let cone = RobustCone::new(&g, r.pusher_cone(i), a.samples);
            RobustDoc {
                holds: cone.is_some(),
                curved: cone.map_or_else(Vec::new, |c| {
                    c.faces
                        .iter()
                        .map(|f| {
                            f.iter()
                                .map(|ray| twist_direction_display(ray.twist, length))
                                .collect()
                        })
                        .collect()
                }),
            }
        });
        let dirs = |c: &MotionCone| {
            c.edges()
                .iter()
                .map(|e| twist_direction_display(*e, length))
                .collect()
        };
        let (edges, curved, exact_convex) = match &set {
            Some(set) => {
                let cone = MotionCone::polyhedral(set, &p.friction_cone)
                    .map_err(|e| Invalid(format!("{}: pusher[{i}] ({}): {e}", s.scenario.source, p.name)))?;
                let curved = CurvedCone::new(set, &p.friction_cone, a.samples);
                let faces = curved
                    .faces
                    .iter()
                    .map(|f| {
                        f.iter()
                            .map(|r| twist_direction_display(r.twist, length))
                            .collect()
                    })
                    .collect();
                (
                    dirs(&cone),
                    faces,
                    curved.is_convex(set, &p.friction_cone, CONVEX_TOL),
                )
            }
            None => (Vec::new(), Vec::new(), None),
        };
        pushers.push(PusherDoc {
            name: p.name.clone(),
            kind: match p.shape {
                PusherShape::Point(_) => "point",
                PusherShape::Line(..) => "line",
            },
            friction: p.friction,
            generators: p
                .friction_cone
                .generators()
                .iter()
                .map(|g| wrench_to_display(*g))
                .collect(),
            edges,
            facets: p.friction_cone.facets().iter().map(|&(i, j)| [i, j]).collect(),
            curved,
            gravity_free_edges: dirs(&MotionCone::for_grasp(&free, &p.friction_cone)?),
            exact_convex,
            robust: robust_doc,
        });
    }
    let doc = ConeDoc {
        units: UNITS,
        scenario: s.scenario.source.clone(),
        object: s.scenario.object.name.clone(),
        pose: s.pose.to_display(),
        characteristic_length: length * 1e3,
        grip_force: s.grip,
        holds: grasp.holds(),
        min_grip_to_hold: grasp.min_grip_to_hold(),
        robust: BoxDoc::new(&s, robust_grasp.as_ref()),
        pushers,
    };
    if a.common.json {
        print_json(&doc)?;
        return Ok(crate::Outcome::Done);
    }
    print_table(&doc, &s.scenario, &grasp);
    if let (Some(u), Some(g)) = (&s.scenario.uncertainty, &robust_grasp) {
        out!();
        out!(
            "robust cones over the box {} (DESIGN §3.7):",
            describe_box_of(&s.scenario, u)
        );
        if g.holds() {
            for p in &doc.pushers {
                let rays = p
                    .robust
                    .as_ref()
                    .map_or(0, |r| r.curved.iter().map(Vec::len).sum());
                out!(
                    "  {}: {rays} of {} sampled corner boundary rays bound it{}",
                    p.name,
                    2 * p.facets.len() * a.samples,
                    if rays == 0 {
                        " (empty at this resolution)"
                    } else {
                        ""
                    }
                );
            }
        } else {
            out!(
                "{}",
                doc.robust
                    .weak_corner_lines(u, g, on_table(&s.scenario), "every robust cone", "  ")
            );
        }
    }
    Ok(crate::Outcome::Done)
}

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "NO" }
}

/// The readable summary. On a table nothing grips: the weight presses the
/// object onto it, so the grip line is the table's (DESIGN §3.3).
fn print_table(d: &ConeDoc, s: &Scenario, grasp: &Grasp) {
    out!("scenario  {}  ({})", d.scenario, d.object);
    out!(
        "pose      X {:.2} mm, Z {:.2} mm, θ {:.2}°",
        d.pose[0],
        d.pose[1],
        d.pose[2]
    );
    if on_table(s) {
        out!("table     {}", table_sentence(s, grasp));
        if !d.holds {
            out!("          the object slides down the slope: no motion cone exists on this table");
        }
    } else {
        out!(
            "grip      {} N per finger; holds the object: {} (needs at least {:.3} N)",
            fmt_force(d.grip_force),
            yes(d.holds),
            d.min_grip_to_hold
        );
        if !d.holds {
            out!("          the object slips under its own weight: no motion cone exists at this grip");
        }
    }
    let gen_names = ["a+", "a-", "b+", "b-"];
    for p in &d.pushers {
        out!();
        let convex = p.exact_convex.map_or("n/a", yes);
        out!(
            "pusher {} ({} pusher, friction {:.2}); exact cone convex: {convex}",
            p.name,
            p.kind,
            p.friction
        );
        out!(
            "  {:<4} {:>29}   {:>29}   {:>29}",
            "",
            "generator [N, N, N·mm]",
            "edge [mm/s, mm/s, deg/s]",
            "gravity-free edge"
        );
        for (i, g) in p.generators.iter().enumerate() {
            let name = if p.kind == "point" {
                ["+", "-"].get(i).copied()
            } else {
                gen_names.get(i).copied()
            };
            let edge = p
                .edges
                .get(i)
                .map_or_else(|| format!("{:>29}", "—"), |e| fmt3(*e));
            let free = p.gravity_free_edges.get(i).map_or_else(String::new, |e| fmt3(*e));
            out!("  {:<4} {}   {}   {}", name.unwrap_or("?"), fmt3(*g), edge, free);
        }
        let facets: Vec<String> = p.facets.iter().map(|f| format!("({},{})", f[0], f[1])).collect();
        out!("  facets {}", facets.join(" "));
    }
    out!();
    out!(
        "edges are directions in (mm/s, mm/s, deg/s), scaled to |(vx, vz, ω·L)| = 1 mm/s with L = {:.2} mm\n(the object's radius of gyration); --json adds the sampled curved faces",
        d.characteristic_length
    );
}
