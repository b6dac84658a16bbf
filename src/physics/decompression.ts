/**
 * How fast the incompressible solvers (DFSPH's density solve, PBF's constraint) let a start far
 * denser than ρ0 expand. Each drives a particle's density towards ρ0, but takes back at most
 * R ρ0 per second:
 *   ρ_target,i = max(ρ0, ρ_i − R dt ρ0).
 * Removing an 8× compression in one step needs a displacement of the order of the spacing; the CFL
 * step then shrinks as 1/|v|, the next step needs |v| ∝ 1/dt again, and the speeds grew threefold
 * per step until they overflowed. A cap per step (20 % of ρ0, until 2026-12-21) breaks the first
 * step of that loop but not the rest: as dt shrinks, the same 20 % a step is a faster expansion,
 * and the start at half the spacing still blew up (DFSPH, float64: rms speed 0.7 → 19 m/s in 20
 * steps; PBF on the GPU: 28 % of the stability matrix's energy budget created, limit 5 %). A cap
 * per second makes the expansion's speed, about R times the size of the compressed region,
 * independent of dt (DFSPH, float64, the same start: rms speed ≤ 0.86 m/s over 150 steps at
 * R = 100/s, fully relaxed after ~80 steps; at 50/s pairs stayed at 6 ρ0 and the solve at its
 * maximum iterations; PBF on the GPU: 400 steps, the energy released). R dt at the validated steps
 * (DFSPH 1.3–1.6 ms, PBF ~1.7–1.9 ms: 13–19 %) is above what ordinary flows reach at the start of a
 * step (the still tank's face particles: 9 %); where it acts, the overlay says so.
 */
export const DECOMPRESSION_RATE = 100;

/** ρ_target of a particle at density `density` in a step of dt (the rule above). */
export function decompressionTarget(density: number, restDensity: number, dt: number): number {
  return Math.max(restDensity, density - DECOMPRESSION_RATE * dt * restDensity);
}
