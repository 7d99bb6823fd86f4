//! Mechanics of prehensile pushing (Chavan-Dafle, Holladay, Rodriguez,
//! "In-Hand Manipulation via Motion Cones", RSS 2018).
//!
//! Everything in this crate is SI (m, kg, N, rad, s) in the object frame at the
//! centre of mass; conversion to the paper's mm/g/N/deg happens only in
//! [`units`] and in the scenario loader. See `ARCHITECTURE.md` for where each
//! concept of the paper lives and `docs/DESIGN.md` (cited in these docs as
//! "DESIGN §N") for the equations, the conventions and the scenario format.

pub mod cone_hull;
pub mod construction;
pub mod curved;
pub mod experiment;
pub mod friction_cone;
pub mod geometry;
pub mod grasp;
pub mod gravity;
pub mod kinematics;
pub mod limit_surface;
pub mod motion_cone;
pub mod planner;
pub mod report;
pub mod scenario;
pub mod spatial;
mod spherical;
pub mod stick;
pub mod trajectory;
pub mod units;
pub mod wrench_set;

pub use construction::Construction;
pub use curved::{CurvedCone, RefinedCone};
pub use friction_cone::{FrictionCone, PusherShape};
pub use grasp::Grasp;
pub use gravity::{Gravity, PlaneCase};
pub use kinematics::Pose;
pub use limit_surface::LimitSurface;
pub use motion_cone::MotionCone;
pub use scenario::{Scenario, ScenarioError};
pub use spatial::{Twist, Wrench};
pub use wrench_set::WrenchSet;
