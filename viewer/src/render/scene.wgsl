// The 3D renderer's scene shader: lit or unlit coloured geometry.

struct Uniforms {
    view_proj: mat4x4<f32>,
    // xyz: direction toward the light (world), w unused.
    light: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

struct VOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_main(@location(0) pos: vec3<f32>, @location(1) normal: vec3<f32>, @location(2) color: vec4<f32>) -> VOut {
    var out: VOut;
    out.pos = u.view_proj * vec4<f32>(pos, 1.0);
    // Two-sided Lambert so that a cone face reads as a surface from either
    // side; zero normals (lines) stay unlit.
    var shade = 1.0;
    if (dot(normal, normal) > 0.0) {
        shade = 0.55 + 0.45 * abs(dot(normalize(normal), u.light.xyz));
    }
    out.color = vec4<f32>(color.rgb * shade, color.a);
    return out;
}

@fragment
fn fs_main(in: VOut) -> @location(0) vec4<f32> {
    return in.color;
}
