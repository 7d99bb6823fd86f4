//! Scenarios and plans as documents: a scenario from and to a dict or TOML
//! text, a changed copy (`Scenario.with_`), a plan report read from a file
//! and replayed. The core validates and re-plans; this module only moves
//! documents across the edge (as JSON text, the form both sides share) and
//! names what Python passed in errors.

use crate::invalid;
use motioncone_core::Scenario;
use motioncone_core::replay::{read_report, replay as core_replay};
use motioncone_core::scenario::ScenarioFile;
use motioncone_core::scenario::file::PusherFile;
use motioncone_core::units::show_number;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::Value;
use std::collections::HashMap;
use std::path::PathBuf;

/// `obj` as JSON text; `what` names it when it cannot be.
fn json_text(_py: Python<'_>, obj: &Bound<'_, PyAny>, what: &str) -> PyResult<String> {
    Ok(json_value(obj, what, "")?.to_string())
}

/// `obj` as a JSON value: dicts, lists, tuples, strings, numbers, bools
/// and `None`, and NumPy arrays and scalars as the lists and numbers they
/// hold (`tolist()`), so `from_dict({"object": {"polygon": np.array(…)}})`
/// works. Anything else, a non-string key or a non-finite number is refused
/// naming `what` and the place (`<dict>: object.mass: …`).
pub(crate) fn json_value(obj: &Bound<'_, PyAny>, what: &str, at: &str) -> PyResult<Value> {
    let place = || {
        if at.is_empty() {
            what.to_string()
        } else {
            format!("{what}: {at}")
        }
    };
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if obj.is_instance_of::<PyInt>() {
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(i.into());
        }
        if let Ok(u) = obj.extract::<u64>() {
            return Ok(u.into());
        }
        return Err(invalid(format!(
            "{}: {} is too large a whole number",
            place(),
            obj.repr()?
        )));
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        let x = f.value();
        return serde_json::Number::from_f64(x)
            .map(Value::Number)
            .ok_or_else(|| invalid(format!("{}: {} is not a finite number", place(), show_number(x))));
    }
    if let Ok(t) = obj.cast::<PyString>() {
        return Ok(Value::String(t.to_cow()?.into_owned()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut out = serde_json::Map::new();
        for (k, v) in d.iter() {
            let Ok(key) = k.cast::<PyString>() else {
                return Err(invalid(format!(
                    "{}: the key {} is not a string",
                    place(),
                    k.repr()?
                )));
            };
            let key = key.to_cow()?.into_owned();
            let inner = if at.is_empty() {
                key.clone()
            } else {
                format!("{at}.{key}")
            };
            out.insert(key, json_value(&v, what, &inner)?);
        }
        return Ok(Value::Object(out));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut out = Vec::new();
        for (i, v) in obj.try_iter()?.enumerate() {
            out.push(json_value(&v?, what, &format!("{at}[{i}]"))?);
        }
        return Ok(Value::Array(out));
    }
    // NumPy arrays and scalars (np.float64, np.int32, np.bool_, 0-d arrays).
    let numpy = obj.py().import("numpy")?;
    let is_numpy =
        obj.is_instance(&numpy.getattr("ndarray")?)? || obj.is_instance(&numpy.getattr("generic")?)?;
    if is_numpy {
        return json_value(&obj.call_method0("tolist")?, what, at);
    }
    Err(invalid(format!(
        "{}: a {} is not a number, string, list or dict",
        place(),
        obj.get_type().name()?
    )))
}

/// A JSON document as Python objects (`json.loads`).
pub(crate) fn to_python<'py, T: serde::Serialize>(py: Python<'py>, doc: &T) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(doc).map_err(|e| invalid(e.to_string()))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// The scenario of the dict `d` (the TOML file's keys and units).
pub fn from_dict(py: Python<'_>, d: &Bound<'_, PyAny>, source: &str) -> PyResult<Scenario> {
    if !d.is_instance_of::<PyDict>() {
        return Err(invalid(format!(
            "{source}: expected a dict with the scenario file's tables (object, grasp, pusher, task, …)"
        )));
    }
    let text = json_text(py, d, source)?;
    Scenario::from_json(&text, source).map_err(|e| invalid(e.to_string()))
}

/// What `Scenario.with_` changes: each `Some` replaces the file's value.
pub struct Changes<'a, 'py> {
    /// `grasp.force`, N per finger.
    pub grip: Option<f64>,
    /// `object.mass`, g.
    pub mass: Option<f64>,
    /// Friction coefficients by name: `finger` for `grasp.friction`, else a
    /// pusher's name.
    pub frictions: Option<HashMap<String, f64>>,
    /// A pusher table: replaces the pusher of its name, or is added.
    pub pusher: Option<&'a Bound<'py, PyAny>>,
}

/// `s` with `c` applied to its file, validated as a file would be.
pub fn with_changes(py: Python<'_>, s: &Scenario, c: &Changes<'_, '_>) -> PyResult<Scenario> {
    let mut f: ScenarioFile = s.file.clone();
    if let Some(g) = c.grip {
        f.grasp.force = Some(g);
    }
    if let Some(m) = c.mass {
        f.object.mass = m;
    }
    for (name, &mu) in c.frictions.iter().flatten() {
        if name == "finger" {
            f.grasp.friction = mu;
        } else if let Some(p) = f.pusher.iter_mut().find(|p| p.name == *name) {
            p.friction = mu;
        } else {
            let names: Vec<&str> = f.pusher.iter().map(|p| p.name.as_str()).collect();
            return Err(invalid(format!(
                "frictions: no pusher \"{name}\" in {}; name \"finger\" or one of {}",
                s.source,
                names.join(", ")
            )));
        }
    }
    if let Some(p) = c.pusher {
        let text = json_text(py, p, "pusher")?;
        let mut de = serde_json::Deserializer::from_str(&text);
        let new: PusherFile = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let message = e.inner().to_string();
            let message = message.split(" at line ").next().unwrap_or_default();
            invalid(format!("pusher: {message}"))
        })?;
        match f.pusher.iter_mut().find(|q| q.name == new.name) {
            Some(q) => *q = new,
            None => f.pusher.push(new),
        }
    }
    Scenario::from_file(&f, &s.source).map_err(|e| invalid(e.to_string()))
}

/// `motioncone.load_plan(path)`'s reading: the plan report at `path` as a
/// dict, checked by the core as `mcone plan --replay` checks it (a plan at
/// all, its scenario's hash, its path following from its twists), or
/// `ValueError` in `mcone`'s words naming the field.
#[pyfunction]
pub fn read_plan(py: Python<'_>, path: PathBuf) -> PyResult<Bound<'_, PyAny>> {
    let doc = read_report(&path).map_err(invalid)?;
    to_python(py, &doc)
}

/// `Plan.replay()`: re-plan the plan document `plan` from what it records
/// and compare (DESIGN §6.6), as `mcone plan --replay PLAN --json` does: a
/// dict of `identical`, `first_difference` (`at`, `recorded`, `replayed`,
/// or `None`), `scenario_file_unchanged`, `scenario_sha256_on_disk`, `why`
/// (when it differs and so does the scenario's hash on disk, that, in
/// words; else `None`) and the replayed `report`. An edited plan is refused
/// as `load_plan` refuses it.
#[pyfunction]
pub fn replay<'py>(py: Python<'py>, plan: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    if !plan.is_instance_of::<PyDict>() {
        return Err(invalid(
            "plan: expected the dict of `mcone plan --json` (json.load it first)",
        ));
    }
    let doc = json_value(plan, "plan", "")?;
    let t0 = std::time::Instant::now();
    let r = py.detach(|| core_replay(&doc, "plan")).map_err(invalid)?;
    let mut report = r.report;
    report.time_ms = t0.elapsed().as_secs_f64() * 1e3;
    let out = serde_json::json!({
        "identical": r.difference.is_none(),
        "first_difference": r.difference.as_ref().map(|d| serde_json::json!({
            "at": d.at, "recorded": d.recorded, "replayed": d.replayed
        })),
        "scenario_file_unchanged": r.file_unchanged,
        "scenario_sha256_on_disk": r.hashes.on_disk,
        "why": r.difference.as_ref().and_then(|_| r.hashes.why("plan")),
        "report": report,
    });
    to_python(py, &out)
}
