//! The 3D renderer: its own wgpu pipelines, drawn offscreen (with depth and
//! MSAA) and composited into egui through a paint callback, so that the same
//! code renders a window, a snapshot test and the offscreen benchmark.

pub mod callback;
pub mod camera;
pub mod mesh;
pub mod scene;

pub use callback::SceneCallback;
pub use camera::OrbitCamera;
pub use mesh::{Mesh, Vertex};
pub use scene::SceneRenderer;
#[cfg(not(target_arch = "wasm32"))]
pub mod offscreen;
