//! Only declares a cfg value: pyo3's `multiple-pymethods` registers each
//! `#[pymethods]` block through `inventory`, whose macro tests
//! `target_os = "qnx"` in this crate, a value rustc's cfg check does not
//! know; declaring it keeps `unexpected_cfgs` on for everything else.

fn main() {
    println!("cargo::rustc-check-cfg=cfg(target_os, values(\"qnx\"))");
}
