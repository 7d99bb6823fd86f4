// Composites the offscreen 3D image into egui's pass: one triangle covers
// the viewport egui set for the paint callback, and each pixel is fetched
// exactly (same size, no filtering).

@group(0) @binding(0) var offscreen: texture_2d<f32>;

struct VOut {
    @builtin(position) pos: vec4<f32>,
    // 0..1 across the viewport, top-left origin.
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_blit(@builtin(vertex_index) i: u32) -> VOut {
    let x = f32(i32(i & 1u) * 4 - 1);
    let y = f32(i32(i >> 1u) * 4 - 1);
    var out: VOut;
    out.pos = vec4<f32>(x, y, 0.0, 1.0);
    out.uv = vec2<f32>(x * 0.5 + 0.5, 0.5 - y * 0.5);
    return out;
}

fn fetch(uv: vec2<f32>) -> vec4<f32> {
    let size = vec2<i32>(textureDimensions(offscreen));
    let p = clamp(vec2<i32>(uv * vec2<f32>(size)), vec2<i32>(0), size - 1);
    return textureLoad(offscreen, p, 0);
}

// The offscreen image holds gamma-encoded colours (as egui does); a
// non-sRGB target takes them as they are.
@fragment
fn fs_blit(in: VOut) -> @location(0) vec4<f32> {
    return fetch(in.uv);
}

// An sRGB target re-encodes on write, so decode first.
@fragment
fn fs_blit_srgb(in: VOut) -> @location(0) vec4<f32> {
    let c = fetch(in.uv);
    return vec4<f32>(pow(c.rgb, vec3<f32>(2.2)), c.a);
}
