// Shared by the PBF passes (src/physics/pbf.ts, src/reference/pbf.ts): their uniforms, the
// artificial pressure, and the walls' position projection.

// Host layout: PBF_PARAMS in src/sim/uniforms.ts, reflected from this declaration.
struct PbfParams {
  epsilon: f32,                 // ε of λ_i = −C_i / (Σ |∇C|² + ε) [1/m²]
  artificialPressureScale: f32, // k / D_rest [m²]: s_corr = −scale (W/W(Δq))ⁿ
  inverseKernelAtDeltaQ: f32,   // 1 / W_poly6(Δq) [m³]
  xsph: f32,                    // c of the XSPH smoothing
  decompressionRate: f32,       // R ρ0 [kg/(m³ s)]: the most density the constraint takes back per second
  vorticity: f32,               // ε of the vorticity confinement [m/s] (0: off)
}

// n of s_corr (ARTIFICIAL_PRESSURE_EXPONENT in src/physics/pbf.ts).
override ARTIFICIAL_PRESSURE_EXPONENT: f32 = 4.0;

// s_corr of a pair at distance² r2 < h² (Macklin & Müller 2013, eq. 13).
fn artificialPressure(r2: f32) -> f32 {
  let ratio = params.poly6Scaled * poly6Shape(r2 * params.invH * params.invH) * pbf.inverseKernelAtDeltaQ;
  return -pbf.artificialPressureScale * pow(ratio, ARTIFICIAL_PRESSURE_EXPONENT);
}
