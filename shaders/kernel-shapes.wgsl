// The kernels' shapes in q = r/h (src/physics/kernels.ts), shared by the simulation's passes and the
// render's density slice: W = scale · shape.

// Poly6 (Müller et al. 2003, eq. 20), of q²: W = poly6Scaled · (1 − q²)³.
fn poly6Shape(q2: f32) -> f32 {
  let w = 1.0 - q2;
  return w * w * w;
}

// The cubic spline DFSPH sums density with: W = cubicScaled · cubicShape(q).
fn cubicShape(q: f32) -> f32 {
  if (q <= 0.5) { return (6.0 * q - 6.0) * q * q + 1.0; }
  let w = 1.0 - q;
  return 2.0 * w * w * w;
}
