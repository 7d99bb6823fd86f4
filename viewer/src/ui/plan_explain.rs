//! The Plan tab's words: one vocabulary for how each step of a plan was
//! found, used by the tally, the push-by-push list, the tree's marks, the
//! tour and the glossary, so that they cannot contradict each other; and
//! the straight-to-goal twist's verdict at the current pose, which says
//! why a plan turns. Every verdict here is the core's
//! ([`PlanResult::origins`], [`sticks`]).

use motioncone_core::planner::{PlanResult, Reached};
use motioncone_core::stick::sticks;
use motioncone_core::units::twist_direction_display;
use motioncone_core::{Pose, Scenario, Twist};

/// The one word for how a step was found.
pub fn how_word(r: Reached) -> &'static str {
    match r {
        Reached::Inside => "as wanted",
        Reached::Projected => "projected",
        Reached::Sampled => "sampled",
        Reached::Straight => "straight",
        Reached::Start => "start",
    }
}

/// The words of every step kind, in the order the tally lists them, with
/// what each means (the glossary and the tooltips say the same).
pub const HOW_WORDS: [(Reached, &str); 4] = [
    (
        Reached::Inside,
        "the twist toward the target stuck as it was: it lies inside that pusher's motion cone",
    ),
    (
        Reached::Projected,
        "the twist toward the target slipped for every pusher, so the closest twist on the chosen \
         pusher's exact cone was pushed instead",
    ),
    (
        Reached::Sampled,
        "the baseline's choice: the best of its random twists around the wanted one that stuck",
    ),
    (
        Reached::Straight,
        "a straight push between two poses of the plan (the shortcut, or a straight push to the goal) \
         that stuck",
    ),
];

/// One line explaining the four words (tooltips).
pub fn how_tip() -> String {
    HOW_WORDS
        .iter()
        .map(|(r, what)| format!("{}: {what}.", how_word(*r)))
        .collect::<Vec<_>>()
        .join("\n")
}

/// How many of the plan's steps were found each way, in [`HOW_WORDS`]'
/// order; the counts add up to the plan's steps (every step but the start).
pub fn tally(r: &PlanResult) -> Vec<(Reached, usize)> {
    let origins = r.origins();
    HOW_WORDS
        .iter()
        .map(|(k, _)| (*k, origins.iter().filter(|o| o.reached == *k).count()))
        .collect()
}

/// The tally as a sentence: "3 steps in 2 pushes: 1 projected, 2 straight"
/// (kinds with no step left out).
pub fn tally_text(r: &PlanResult) -> String {
    let steps = r.steps.len().saturating_sub(1);
    let pushes = r.pushes().len();
    let parts: Vec<String> = tally(r)
        .into_iter()
        .filter(|(_, n)| *n > 0)
        .map(|(k, n)| format!("{n} {}", how_word(k)))
        .collect();
    if parts.is_empty() {
        return if r.found {
            "No step: the start is within the goal's tolerance.".into()
        } else {
            "No step: no push from the start came closer to the goal.".into()
        };
    }
    format!(
        "{steps} step{} in {pushes} push{}: {}",
        plural(steps),
        if pushes == 1 { "" } else { "es" },
        parts.join(", ")
    )
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// The plan as words, push by push (`PlanResult::pushes`, as the
/// summary's `pushes:` counts them), each with how each of its steps was
/// found (`PlanResult::origins`), e.g. `bottom (projected, projected) ->
/// right (straight)`.
pub fn step_words(r: &PlanResult) -> String {
    // One word per step with a push, in order: the pushes take them in turn.
    let mut hows = r
        .steps
        .iter()
        .zip(r.origins())
        .filter(|(s, _)| s.push.is_some())
        .map(|(_, o)| how_word(o.reached));
    let words: Vec<String> = r
        .pushes()
        .iter()
        .map(|p| {
            let these: Vec<&str> = hows.by_ref().take(p.twists.len()).collect();
            format!("{} ({})", p.name, these.join(", "))
        })
        .collect();
    if words.is_empty() {
        if r.found {
            "none: the start is the goal".into()
        } else {
            "none: the closest node reached is the start".into()
        }
    } else {
        words.join(" -> ")
    }
}

/// Where the playback is, in the one counting the page uses: the plan's
/// steps (edges, one unit of the scrub slider) and its pushes (the
/// Previous/Next push buttons), e.g. `step 4 of 6 · push 3 of 3`; at the
/// start, how many there are.
pub fn position_words(step: usize, steps: usize, push: usize, pushes: usize) -> String {
    if step == 0 {
        format!(
            "start · {steps} step{} in {pushes} push{}",
            plural(steps),
            if pushes == 1 { "" } else { "es" }
        )
    } else {
        format!("step {step} of {steps} · push {push} of {pushes}")
    }
}

/// A twist's direction as the page shows it: scaled to unit speed,
/// `|(v_x, v_z, ω·L)| = 1 mm/s` (the core's `twist_direction_display`, as
/// `mcone cone` prints edges), since only the direction decides whether a
/// push sticks; two parallel twists read the same.
pub fn direction_text(v: Twist, length: f64) -> String {
    let [x, z, w] = twist_direction_display(v, length);
    // +0.0 turns a rounded -0.00 into 0.00.
    let r = |a: f64| (a * 100.0).round() / 100.0 + 0.0;
    format!("[{:.2}, {:.2}, {:.2}]", r(x), r(z), r(w))
}

/// What the tooltip of a step's text says the directions are.
pub const DIRECTION_TIP: &str = "Directions are twists scaled to unit speed, |(vx, vz, ω·L)| = 1 mm/s with L \
     the object's characteristic length, in (mm/s, mm/s, deg/s): only a push's direction decides whether it \
     sticks, so a step's speed is left out.";

/// The sentence about the step in progress: `position` (from
/// [`position_words`]), how the step was found, by pusher `name`, its
/// `wanted` and `chosen` twists (the planner's record) in directions.
/// Whether the wanted twist slipped is the planner's word (`reached`),
/// never a comparison of numbers: the baseline scales a wanted twist that
/// stuck down to its step, a parallel twist.
pub fn step_text(
    position: &str,
    reached: Reached,
    name: &str,
    wanted: Twist,
    chosen: Twist,
    length: f64,
) -> String {
    let (w, c) = (direction_text(wanted, length), direction_text(chosen, length));
    match reached {
        Reached::Straight => format!(
            "{position}: a straight push by {name} in direction {c} to the plan's next pose; it sticks."
        ),
        Reached::Inside | Reached::Start => format!(
            "{position}: pushed by {name} in the wanted direction {c}, which stuck as it was ({}).",
            how_word(Reached::Inside)
        ),
        Reached::Projected => format!(
            "{position}: the wanted direction {w} (grey rod) slipped for every pusher; pushed {c} by {name} \
             instead, the closest direction on its exact cone (black rod, {}).",
            how_word(reached)
        ),
        Reached::Sampled => format!(
            "{position}: wanted {w} (grey rod); the baseline pushed {c} by {name} (black rod, {}: the best of \
             its random twists around the wanted one that stuck).",
            how_word(reached)
        ),
    }
}

/// Whether the step text shows the wanted twist as a rod of its own: only
/// where it differs in direction from the push, by the planner's word.
pub fn shows_wanted(reached: Reached) -> bool {
    matches!(reached, Reached::Projected | Reached::Sampled)
}

/// What a robust plan's push in progress does over the box, by the
/// core's robust stick test at both corners: the one sentence the Plan
/// tab says about robustness at a step (the twist picture's sentence is
/// about the cones).
pub fn robust_push_words(name: &str, box_text: &str, robust: bool) -> String {
    if robust {
        format!(
            "Robust: this push by {name} sticks for every member of the box ({box_text}), by the exact test at both of its corners."
        )
    } else {
        format!("Not robust here: this push by {name} slips for some member of the box ({box_text}).")
    }
}

/// Where each push of the plan starts, in playback time (edges), and the
/// end: `[0, …, steps]`.
pub fn push_bounds(r: &PlanResult) -> Vec<f64> {
    let mut bounds = vec![0.0];
    let mut edges = 0;
    for p in r.pushes() {
        edges += p.twists.len();
        bounds.push(edges as f64);
    }
    bounds
}

/// The straight push from `pose` to the task's goal (SI twist, held for
/// unit time), and per pusher whether it sticks there (the exact test at
/// `grasp`), file order.
pub fn straight_to_goal(
    scenario: &Scenario,
    grasp: &motioncone_core::Grasp,
    pose: &Pose,
) -> Option<(Twist, Vec<bool>)> {
    let v = pose.twist_to(&scenario.task.goal, scenario.grasp.at, scenario.object.com);
    (v.0.norm() > 1e-12).then(|| {
        let verdicts = scenario
            .pushers
            .iter()
            .map(|p| sticks(grasp, &p.friction_cone, v))
            .collect();
        (v, verdicts)
    })
}

/// The sentence under the playback about the straight-to-goal twist's
/// verdicts: in no cone (why the plan turns) or in which.
pub fn straight_sentence(names: &[String], verdicts: &[bool]) -> String {
    let sticking: Vec<&str> = names
        .iter()
        .zip(verdicts)
        .filter(|(_, s)| **s)
        .map(|(n, _)| n.as_str())
        .collect();
    if sticking.is_empty() {
        "Straight to the goal: slips for every pusher; it is in no cone, and that is why the plan turns."
            .into()
    } else {
        format!(
            "Straight to the goal: sticks for {}, so a push by it could go straight from here.",
            sticking.join(", ")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_straight_sentence_says_why_a_plan_turns() {
        let names = ["left".to_string(), "right".to_string()];
        assert!(straight_sentence(&names, &[false, false]).contains("in no cone"));
        let s = straight_sentence(&names, &[false, true]);
        assert!(s.contains("sticks for right") && !s.contains("left"));
    }

    /// The baseline scales a wanted twist that stuck down to its step: the
    /// two are parallel, and the text says one direction, as wanted.
    #[test]
    fn parallel_twists_read_as_one_direction() {
        let wanted = Twist::new(0.0136, 0.0154, 0.227);
        // The baseline's step: the same direction at 0.3 of the speed.
        let chosen = Twist(wanted.0 * 0.3);
        let l = 0.05;
        assert_eq!(direction_text(wanted, l), direction_text(chosen, l));
        let s = step_text(
            "step 4 of 6 · push 3 of 3",
            Reached::Inside,
            "left",
            wanted,
            chosen,
            l,
        );
        assert!(s.contains("as wanted") && !s.contains("slipped"), "{s}");
        assert_eq!(s.matches(&direction_text(chosen, l)).count(), 1, "{s}");
        assert!(!shows_wanted(Reached::Inside) && shows_wanted(Reached::Projected));
        let p = step_text(
            "step 1 of 2 · push 1 of 1",
            Reached::Projected,
            "left",
            wanted,
            Twist::new(0.01, 0.0, 0.0),
            l,
        );
        assert!(p.contains("slipped") && p.contains("[1.00, 0.00, 0.00]"), "{p}");
    }

    #[test]
    fn the_position_counts_steps_and_pushes_alike() {
        assert_eq!(position_words(4, 6, 3, 3), "step 4 of 6 · push 3 of 3");
        assert_eq!(position_words(0, 6, 0, 3), "start · 6 steps in 3 pushes");
        assert_eq!(position_words(0, 1, 0, 1), "start · 1 step in 1 push");
    }

    #[test]
    fn every_step_kind_has_one_word() {
        let words: Vec<&str> = HOW_WORDS.iter().map(|(r, _)| how_word(*r)).collect();
        assert_eq!(words, ["as wanted", "projected", "sampled", "straight"]);
    }
}
