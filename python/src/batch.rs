//! One call's twists, poses and grips as NumPy arrays broadcast together
//! (twists and poses over all but their last axis of 3, grips over all
//! theirs): each checked as `mcone` checks `--twist`, `--pose` and `--grip`,
//! refusals naming the argument and the element (`pose: row 2: …`). The
//! support is built once per distinct (pose, grip) cell of the poses'
//! and grips' own broadcast, not once per twist: a sweep of 100 000 twists
//! at one pose costs one support.

use crate::arrays::{self, Broadcast, at, broadcast, floats, triples};
use crate::{Scenario, TABLE_GRIP, invalid};
use motioncone_core::gravity::SupportKind;
use motioncone_core::{Grasp, Pose};
use numpy::PyUntypedArrayMethods;
use pyo3::prelude::*;

/// The broadcast cells of one call.
pub(crate) struct Batch {
    /// The broadcast shape (of the result, less any trailing axis).
    pub shape: Vec<usize>,
    /// The twists as given (mm/s, mm/s, deg/s), checked; empty for a call
    /// without twists.
    pub twists: Vec<[f64; 3]>,
    /// Per cell: its twist's index in `twists`.
    pub twist_of: Vec<usize>,
    /// The distinct (pose, grip) settings, checked.
    pub settings: Vec<(Pose, f64)>,
    /// Per cell: its setting's index in `settings`.
    pub setting_of: Vec<usize>,
}

impl Batch {
    /// Every cell in C order: its twist (as given) and its setting's index.
    pub fn cells(&self) -> impl Iterator<Item = ([f64; 3], usize)> + '_ {
        self.twist_of
            .iter()
            .zip(&self.setting_of)
            .map(|(&t, &s)| (self.twists[t], s))
    }
}

impl Scenario {
    /// The support at each of `b`'s settings, in order.
    pub(crate) fn grasps(&self, b: &Batch) -> Vec<Grasp> {
        b.settings
            .iter()
            .map(|(p, g)| self.inner.grasp_at(p, *g))
            .collect()
    }

    /// `pose` (…×3, mm, mm, deg) checked element by element, and its batch
    /// shape; `None`: the task's start, shape `()`.
    fn poses(&self, pose: Option<&Bound<'_, PyAny>>) -> PyResult<(Vec<usize>, Vec<usize>, Vec<Pose>)> {
        let Some(obj) = pose else {
            return Ok((vec![], vec![], vec![self.inner.task.start]));
        };
        let what = "(X mm, Z mm, θ deg)";
        let a = floats(obj, "pose", &format!("poses {what}"))?;
        let (batch, rows) = triples(&a, "pose", what)?;
        let poses = rows
            .iter()
            .enumerate()
            .map(|(i, &p)| {
                self.checked_pose(p)
                    .map_err(|why| invalid(format!("pose: {}{why}", at(&batch, i))))
            })
            .collect::<PyResult<_>>()?;
        Ok((a.shape().to_vec(), batch, poses))
    }

    /// `grip` (any shape, N per finger) checked element by element, and its
    /// shape; `None`: the file's `grasp.force`, shape `()`.
    fn grips(&self, grip: Option<&Bound<'_, PyAny>>) -> PyResult<(Vec<usize>, Vec<f64>)> {
        let Some(obj) = grip else {
            return Ok((vec![], vec![self.inner.grasp.force]));
        };
        let a = floats(obj, "grip", "grip forces (N per finger)")?;
        let shape = a.shape().to_vec();
        // On a table no grip is taken at all: said once, not per element.
        if self.inner.gravity.support() == SupportKind::Table {
            return Err(invalid(format!("grip: {TABLE_GRIP}")));
        }
        let grips = a
            .as_array()
            .iter()
            .enumerate()
            .map(|(i, &g)| {
                self.checked_grip(g)
                    .map_err(|why| invalid(format!("grip: {}{why}", at(&shape, i))))
            })
            .collect::<PyResult<_>>()?;
        Ok((shape, grips))
    }

    /// The cells of `twists` (named `twist_name` in refusals; `None` for a
    /// call without twists), `pose` and `grip` broadcast together.
    pub(crate) fn batch(
        &self,
        twists: Option<(&Bound<'_, PyAny>, &str)>,
        pose: Option<&Bound<'_, PyAny>>,
        grip: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Batch> {
        let (twist_shape, twist_batch, twist_rows) = match twists {
            Some((obj, name)) => {
                let (batch, rows) = arrays::twists(obj, name)?;
                let mut shape = batch.clone();
                shape.push(3);
                (Some((name, shape)), batch, rows)
            }
            None => (None, vec![], vec![]),
        };
        let (pose_shape, pose_batch, poses) = self.poses(pose)?;
        let (grip_shape, grips) = self.grips(grip)?;
        // Checked together first, so a mismatch names every argument given.
        let mut names = vec![];
        let mut shown = vec![];
        let mut batches: Vec<&[usize]> = vec![];
        if let Some((name, shape)) = &twist_shape {
            names.push(*name);
            shown.push(shape.clone());
            batches.push(&twist_batch);
        }
        if pose.is_some() {
            names.push("pose");
            shown.push(pose_shape);
            batches.push(&pose_batch);
        }
        if grip.is_some() {
            names.push("grip");
            shown.push(grip_shape.clone());
            batches.push(&grip_shape);
        }
        broadcast(&batches, &names, &shown)?;
        // The settings over the poses' and grips' own broadcast …
        let pg: Broadcast = broadcast(&[&pose_batch, &grip_shape], &names, &shown)?;
        let settings: Vec<(Pose, f64)> = pg.index[0]
            .iter()
            .zip(&pg.index[1])
            .map(|(&p, &g)| (poses[p], grips[g]))
            .collect();
        // … then the twists against them.
        let (shape, twist_of, setting_of) = if twists.is_some() {
            let mut all = broadcast(&[&twist_batch, &pg.shape], &names, &shown)?;
            let setting_of = all.index.pop().unwrap_or_default();
            let twist_of = all.index.pop().unwrap_or_default();
            (all.shape, twist_of, setting_of)
        } else {
            let n = settings.len();
            (pg.shape, vec![], (0..n).collect())
        };
        Ok(Batch {
            shape,
            twists: twist_rows,
            twist_of,
            settings,
            setting_of,
        })
    }
}
