/**
 * Martin & Moyce (1952), "An experimental study of the collapse of liquid columns on a rigid
 * horizontal plane", Phil. Trans. R. Soc. A 244: surge-front position of a collapsing water column
 * of width a = 2.25 in = 0.05715 m, released at t = 0 (as tabulated by Martin & Moyce, Tables 2
 * and 6).
 *
 * Z = x_front / a, with x measured from the wall the column leans on (Z = 1 at t = 0).
 * n² = 2 (height 2a, the column the scenes use): T = t·√(2g/a).
 * The experiment's gate release is not instantaneous; comparisons often shift the simulated time
 * by about +0.175 in T (n² = 2). The report states which it uses.
 */
export const MARTIN_MOYCE_A = 0.05715;

/** [T, Z] for the column of height 2a (n² = 2), T = t √(2g/a). */
export const SURGE_N2_2: readonly (readonly [number, number])[] = [
  [0.41, 1.11],
  [0.84, 1.22],
  [1.19, 1.44],
  [1.43, 1.67],
  [1.63, 1.89],
  [1.83, 2.11],
  [1.98, 2.33],
  [2.2, 2.56],
  [2.32, 2.78],
  [2.51, 3.0],
  [2.65, 3.22],
  [2.83, 3.44],
  [2.98, 3.67],
  [3.11, 3.89],
  [3.33, 4.11],
];

/** The time shift (in T) for the gate release that published comparisons use for n² = 2. */
export const GATE_RELEASE_SHIFT = 0.175;
