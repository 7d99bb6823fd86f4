//! Mechanics of prehensile pushing (Chavan-Dafle, Holladay, Rodriguez,
//! "In-Hand Manipulation via Motion Cones", RSS 2018).
//!
//! An object held in a parallel-jaw grasp is pushed against fixed features of
//! the world (*pushers*) so that it slides in the fingers. For each pusher,
//! its **motion cone** holds every object twist that pusher can cause
//! without slipping; chaining sticking pushes regrasps the object. This crate
//! computes the pieces and a planner over them:
//!
//! - [`Scenario`]: object, grasp, gravity, pushers and task, loaded from TOML
//!   (DESIGN §5); [`Scenario::grasp_at`] gives the [`Grasp`] (the
//!   [`LimitSurface`], where the fingers sit, gravity) at a [`Pose`].
//! - [`sticks`], [`stick_margin`], [`grip_interval`]: the exact stick test of
//!   a [`Twist`] against a pusher's [`FrictionCone`], and the grip forces
//!   that make it stick (DESIGN §3.4, §3.5).
//! - [`WrenchSet`], [`MotionCone`], [`CurvedCone`], [`RefinedCone`]: the
//!   polyhedral cone of the paper, the exact curved cone and its refinement.
//! - [`RobustScenario`], [`RobustGrasp`], [`RobustCone`]: pushes that stick
//!   for every friction, grip and mass in an [`Uncertainty`] box, decided by
//!   two exact tests at the box's corners (DESIGN §3.7).
//! - [`planner::plan`]: the T-RRT* regrasp planner of Algorithm 1 (DESIGN §4).
//!
//! **Units and frames.** Everything in this crate is SI (m, kg, N, rad, s).
//! Twists are the object's motion relative to the gripper, at the centre of
//! mass, along the object's axes; wrenches act at the COM, along the object's
//! axes (DESIGN §2). Conversion to the paper's mm/g/N/deg happens only in
//! [`units`], in the scenario loader and in the display-unit constructors
//! ([`Twist::from_mm_deg`], [`Pose::from_mm_deg`], [`Wrench::from_n_nmm`]).
//! See `ARCHITECTURE.md` for where each concept of the paper lives and
//! `docs/DESIGN.md` (cited in these docs as "DESIGN §N") for the equations,
//! the conventions and the scenario format.
//!
//! # Example: does a push stick?
//!
//! The rectangle of the paper's validation experiment, held at 45 N, pushed
//! 10 mm/s to the right relative to the fingers: the `left` pusher can do it
//! at any grip above 3.695 N, the `right` one never, and the `bottom` one only
//! at grips below 0.887 N, too weak to hold the object at all (1.109 N).
//! These are the numbers `mcone check assets/scenarios/rect-validation.toml
//! --twist=10,0,0` prints.
//!
//! ```
//! use motioncone_core::{MotionCone, Scenario, Twist, WrenchSet, grip_interval, sticks};
//!
//! let scenario = Scenario::from_toml(
//!     include_str!("../../assets/scenarios/rect-validation.toml"),
//!     "rect-validation.toml",
//! )?;
//! // The support at the task's start, with the file's grip (N per finger).
//! let grasp = scenario.grasp_at(&scenario.task.start, scenario.grasp.force);
//! assert!(grasp.holds());
//! let set = WrenchSet::new(&grasp).ok_or("the grasp does not hold the object")?;
//!
//! // 10 mm/s to the right, no rotation (stored in SI: 0.01 m/s).
//! let v = Twist::from_mm_deg(10.0, 0.0, 0.0);
//!
//! let left = &scenario.pusher("left").ok_or("no left pusher")?.friction_cone;
//! let cone = MotionCone::polyhedral(&set, left)?;
//! assert!(sticks(&grasp, left, v)); // the exact test
//! assert!(cone.contains(v)); // the paper's polyhedral cone agrees
//! let grip = grip_interval(&grasp, left, v).ok_or("no grip sticks")?;
//! println!("left: grip {:.3} .. {:?} N", grip.min, grip.max);
//! assert!((grip.min - 3.695).abs() < 5e-4 && grip.max.is_none());
//!
//! let right = &scenario.pusher("right").ok_or("no right pusher")?.friction_cone;
//! assert!(!sticks(&grasp, right, v));
//! assert!(grip_interval(&grasp, right, v).is_none());
//!
//! let bottom = &scenario.pusher("bottom").ok_or("no bottom pusher")?.friction_cone;
//! assert!(!sticks(&grasp, bottom, v));
//! let grip = grip_interval(&grasp, bottom, v).ok_or("no grip sticks")?;
//! let max = grip.max.ok_or("unbounded")?;
//! assert!(grip.min == 0.0 && (max - 0.887).abs() < 5e-4);
//! // Below 0.887 N the grasp cannot hold the object anyway.
//! assert!(grasp.min_grip_to_hold() > max);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Example: plan a regrasp
//!
//! [`planner::plan`] runs the search to the end; `should_stop(iteration)`
//! is the caller's time budget (the core has no clock, so it runs on wasm).
//! Every edge of the plan is one constant twist held for 1 s that sticks by
//! the exact test.
//!
//! ```
//! use motioncone_core::Scenario;
//! use motioncone_core::planner::{PlannerConfig, plan};
//!
//! // Slide the rectangle 10 mm to the right in the grasp.
//! let scenario = Scenario::from_toml(
//!     include_str!("../../assets/scenarios/rect-validation.toml"),
//!     "rect-validation.toml",
//! )?;
//! let config = PlannerConfig::for_scenario(&scenario); // seed 0, the file's grip
//! let result = plan(&scenario, &config, &mut |_iteration| false)?;
//! assert!(result.found);
//!
//! let end = result.steps.last().ok_or("an empty plan")?.pose.to_mm_deg();
//! let goal = scenario.task.goal.to_mm_deg();
//! let tolerance = scenario.task.tolerance.to_mm_deg();
//! for k in 0..3 {
//!     assert!((end[k] - goal[k]).abs() <= tolerance[k]);
//! }
//! for push in result.pushes() {
//!     let (from, to) = (push.from.to_mm_deg(), push.to.to_mm_deg());
//!     println!("{}: {from:.2?} -> {to:.2?} (mm, mm, deg)", scenario.pushers[push.pusher].name);
//! }
//! // Pushing the object right relative to the fingers is the left pusher's job.
//! assert!(!result.pushes().is_empty());
//! assert!(result.pushes().iter().all(|p| p.name == "left"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod cone_cut;
pub mod cone_gap;
pub mod cone_hull;
pub mod construction;
pub mod control;
pub mod curved;
pub mod diagnosis;
pub mod experiment;
pub mod face_bend;
pub mod friction_cone;
pub mod geometry;
pub mod grasp;
pub mod gravity;
pub mod import;
pub mod kinematics;
pub mod limit_surface;
pub mod lint;
pub mod motion_cone;
pub mod outcome;
pub mod palette;
pub mod planner;
pub mod replay;
pub mod report;
pub mod robust;
pub mod scenario;
pub mod spatial;
mod spherical;
pub mod stick;
pub mod trajectory;
pub mod units;
pub mod validation_report;
pub mod wrench_set;

pub use construction::Construction;
pub use curved::{CurvedCone, RefinedCone};
pub use friction_cone::{FrictionCone, PusherShape};
pub use grasp::Grasp;
pub use gravity::{Gravity, PlaneCase};
pub use kinematics::Pose;
pub use limit_surface::LimitSurface;
pub use motion_cone::MotionCone;
pub use robust::{RobustCone, RobustGrasp, RobustScenario, Uncertainty};
pub use scenario::{Scenario, ScenarioError};
pub use spatial::{Twist, Wrench};
pub use stick::{GripInterval, STICK_TOL, grip_interval, stick_margin, sticks};
pub use wrench_set::WrenchSet;
