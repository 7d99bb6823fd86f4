//! The grasp and the task edited on the picture: the finger patch dragged
//! to another place on the object (`grasp.at`), and the start and goal
//! poses moved by their centre of mass or turned about it by their knob
//! (`task.start`, `task.goal`).
//!
//! A pose `q = (X, Z, θ)` places object point `p` at `R(θ)(p − at) + (X, Z)`
//! in the gripper frame (DESIGN §2), so a pose's centre of mass sits at
//! `R(θ)(com − at) + (X, Z)`; moving it keeps `θ`, turning it keeps the
//! centre of mass where it is.

use super::{Handle, Place, TaskPose, round_to, to_mm};
use crate::model::Settings;
use motioncone_core::gravity::SupportKind;
use motioncone_core::kinematics::rotate;
use motioncone_core::spatial::Vec2;
use motioncone_core::{Pose, Scenario};

/// The step a turned pose's angle snaps to (degrees).
pub const TURN_STEP_DEG: f64 = 0.5;

/// Where pose `q`'s centre of mass is in the gripper frame.
fn com_at(s: &Scenario, q: &Pose) -> Vec2 {
    rotate(q.theta, s.object.com - s.grasp.at) + Vec2::new(q.x, q.z)
}

/// The finger patch (held in fingers only: a table's support is under the
/// centre of mass) and each task pose's centre and knob.
pub fn handles(s: &Scenario) -> Vec<(Handle, Place)> {
    let mut out = Vec::new();
    for (which, q) in [(TaskPose::Start, s.task.start), (TaskPose::Goal, s.task.goal)] {
        let centre = com_at(s, &q);
        out.push((Handle::Pose { which, turn: false }, Place::Gripper(centre)));
        let knob = Place::Knob {
            centre,
            theta: q.theta,
        };
        out.push((Handle::Pose { which, turn: true }, knob));
    }
    if s.gravity.support() == SupportKind::Fingers {
        out.push((Handle::Patch, Place::Gripper(Vec2::zeros())));
    }
    out
}

/// Put the finger patch at object point `p` (m) of the object shown at
/// `pose`: the grasp point `at` for which the finger is at `p` there.
pub fn move_patch(settings: &mut Settings, pose: &Pose, p: Vec2) {
    let at = p + rotate(-pose.theta, Vec2::new(pose.x, pose.z));
    settings.file.grasp.at = to_mm(at).map(|v| round_to(v, 0.1));
}

/// Move pose `which` so that its centre of mass is at gripper point `g`
/// (m), or with `turn`, turn it about its centre of mass so that its knob
/// points at `g`. The configuration shown follows the start when it was
/// at the start.
pub fn move_pose(settings: &mut Settings, s: &Scenario, which: TaskPose, turn: bool, g: Vec2) {
    let q = match which {
        TaskPose::Start => s.task.start,
        TaskPose::Goal => s.task.goal,
    };
    let arm = s.object.com - s.grasp.at;
    let theta = if turn {
        let d = g - com_at(s, &q);
        if d.norm() == 0.0 {
            return;
        }
        // The knob is on the object's +Z axis: at angle θ + 90°. Of the
        // angles that point there, the one nearest the pose's own.
        let to = d.y.atan2(d.x) - std::f64::consts::FRAC_PI_2;
        let tau = std::f64::consts::TAU;
        let near = to + ((q.theta - to) / tau).round() * tau;
        round_to(near.to_degrees(), TURN_STEP_DEG).to_radians()
    } else {
        q.theta
    };
    let centre = if turn { com_at(s, &q) } else { g };
    let xz = centre - rotate(theta, arm);
    let [x, z] = to_mm(xz).map(|v| round_to(v, 0.1));
    let new = [x, z, round_to(theta.to_degrees(), 1e-6)];
    match which {
        TaskPose::Start => {
            let old = q.to_display();
            if settings.pose.iter().zip(old).all(|(a, b)| (a - b).abs() < 1e-6) {
                settings.pose = new;
            }
            settings.file.task.start = Some(new);
        }
        TaskPose::Goal => settings.file.task.goal = new,
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;

    use crate::model::t_shape as t;

    #[test]
    fn the_patch_goes_where_it_is_dropped_on_the_object() {
        let mut st = t();
        // At q = 0 the finger is at `at`; put it on the stem.
        move_patch(&mut st, &Pose::default(), Vec2::new(0.0, -0.01));
        assert_eq!(st.file.grasp.at, [0.0, -10.0]);
        // At the goal [25, 17.5, 0] the finger sits 25 mm left and 17.5 mm
        // lower on the object than `at`: dropping it at [2, -2.5] there
        // gives back the file's [27, 15].
        let goal = Pose::from_display([25.0, 17.5, 0.0]);
        move_patch(&mut st, &goal, Vec2::new(0.002, -0.0025));
        assert_eq!(st.file.grasp.at, [27.0, 15.0]);
        assert!(st.scenario().is_ok());
    }

    #[test]
    fn a_pose_moves_by_its_centre_of_mass_and_turns_about_it() {
        let mut st = t();
        let s = st.scenario().unwrap();
        let goal_com = com_at(&s, &s.task.goal);
        move_pose(
            &mut st,
            &s,
            TaskPose::Goal,
            false,
            goal_com + Vec2::new(-0.005, 0.0),
        );
        assert_eq!(st.file.task.goal, [20.0, 17.5, 0.0]);
        let s = st.scenario().unwrap();
        // Knob to the left of the centre: turned a quarter counter-clockwise.
        let c = com_at(&s, &s.task.goal);
        move_pose(&mut st, &s, TaskPose::Goal, true, c + Vec2::new(-0.03, 0.0001));
        let g = st.file.task.goal;
        assert_eq!(g[2], 90.0);
        let turned = Pose::from_display(g);
        assert!(
            (com_at(&s, &turned) - c).norm() < 2e-4,
            "about the centre of mass"
        );
    }

    #[test]
    fn the_configuration_shown_follows_the_start_when_it_was_there() {
        let mut st = t();
        let s = st.scenario().unwrap();
        let c = com_at(&s, &s.task.start);
        move_pose(&mut st, &s, TaskPose::Start, false, c + Vec2::new(0.0, 0.002));
        assert_eq!(st.file.task.start, Some([0.0, 2.0, 0.0]));
        assert_eq!(st.pose, [0.0, 2.0, 0.0]);
        let s = st.scenario().unwrap();
        st.pose = [1.0, 1.0, 0.0];
        move_pose(&mut st, &s, TaskPose::Start, false, c);
        assert_eq!(st.pose, [1.0, 1.0, 0.0], "not at the start: stays");
    }
}
