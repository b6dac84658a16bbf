import type { CreateProgress } from '../sim/simulation.ts';

/**
 * How far a start has got (FluidApp.create): filling the lattice, writing it to the GPU, then
 * compiling the passes. A fill or upload that fits one slice of the main thread
 * (src/physics/sliced.ts) is not reported, so a small start goes straight to compiling.
 */
export type StartProgress = { readonly stage: 'filling'; readonly particles: number; readonly fraction: number } | CreateProgress;

/** The start's progress in the words of the card over the canvas, e.g. "filling 4,194,304 particles… 40 %". */
export function startProgressText(p: StartProgress): string {
  // Floored: "100 %" only once a stage is done.
  const percent = (fraction: number) => `${Math.floor(100 * fraction)} %`;
  switch (p.stage) {
    case 'filling':
      return `filling ${p.particles.toLocaleString('en')} particles… ${percent(p.fraction)}`;
    case 'uploading':
      return `uploading to the GPU… ${percent(p.fraction)}`;
    case 'compiling':
      return 'compiling shaders…';
  }
}
