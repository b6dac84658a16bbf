import { CFL_WARNING, type FrameStats } from './fluid-app.ts';

const pct = (x: number) => `${(100 * x).toFixed(2)} %`;

const SOLVER_NAMES: Record<FrameStats['solver'], string> = { wcsph: 'WCSPH', dfsph: 'DFSPH' };

/** DFSPH has no speed of sound: its "sound" limit is the flow's CFL limit λ h/|v|max. */
const limitName = (s: FrameStats) => (s.solver === 'dfsph' && s.limitedBy === 'sound' ? 'flow speed' : s.limitedBy);

/** The statistics overlay: one line per figure, the per-pass breakdown on demand (click). */
export class StatsOverlay {
  readonly element: HTMLElement;
  private readonly lines: HTMLElement;
  private readonly breakdown: HTMLElement;
  private expanded = false;
  private smoothedFps = 0;

  constructor(doc: Document) {
    this.element = doc.createElement('div');
    this.element.className = 'sph-stats';
    this.element.title = 'click for the per-pass GPU times';
    this.lines = doc.createElement('div');
    this.breakdown = doc.createElement('div');
    this.breakdown.className = 'sph-breakdown';
    this.breakdown.hidden = true;
    this.element.append(this.lines, this.breakdown);
    this.element.addEventListener('click', () => {
      this.expanded = !this.expanded;
      this.breakdown.hidden = !this.expanded;
    });
  }

  update(s: FrameStats): void {
    this.smoothedFps = this.smoothedFps === 0 ? s.fps : 0.9 * this.smoothedFps + 0.1 * s.fps;
    const rows = [
      `${s.particles.toLocaleString('en')} particles · ${s.stepsPerFrame} steps/frame`,
      `${this.smoothedFps.toFixed(0)} fps · frame ${s.frameMs.toFixed(1)} ms`,
      `step ${s.stepMs !== null ? `${s.stepMs.toFixed(2)} ms` : '–'} · render ${s.renderMs !== null ? `${s.renderMs.toFixed(2)} ms` : '–'} (GPU)`,
      `t = ${s.simTime.toFixed(3)} s · ${s.speed > 0 ? `${s.speed >= 0.995 ? 'real time' : `×${s.speed.toPrecision(2)} real time`}` : ''}`,
      `${SOLVER_NAMES[s.solver]} · dt = ${(s.dt * 1000).toPrecision(3)} ms${s.limitedBy ? ` (adaptive, ${limitName(s)} limit)` : ' (fixed)'}`,
    ];
    if (s.solves) {
      const { divergence: dv, density: rho } = s.solves;
      rows.push(`solver iterations: divergence ${dv.iterations} (error ${pct(dv.error)}), density ${rho.iterations} (error ${pct(rho.error)})`);
    }
    if (s.fluid) {
      rows.push(`max speed ${s.fluid.maxSpeed.toFixed(2)} m/s`);
      rows.push(`density error: max ${pct(s.fluid.maxCompression)} (compression), mean |Δρ|/ρ0 ${pct(s.fluid.meanDeviation)} (free surface included)`);
      if (s.fluid.nonFinite > 0) rows.push(`⚠ ${s.fluid.nonFinite} particles NaN/∞`);
    }
    if (s.escaped > 0) rows.push(`⚠ ${s.escaped} particles put back into the tank`);
    const v = s.validation;
    if (v?.kind === 'dam-break')
      rows.push(`front Z = x/a ${v.Z.toFixed(2)} at T = ${v.T.toFixed(2)}; Martin & Moyce: ${v.experimentZ !== null ? v.experimentZ.toFixed(2) : 'not measured at this T'}`);
    if (v?.kind === 'hydrostatic')
      rows.push(`p/2 vs ρ0 g (H − y) now: error ${pct(v.pressureL2)}, ∇p ratio ${v.gradientRatio.toFixed(2)}, density max ${pct(v.densityMax)} / mean ${pct(v.densityMean)}, mean speed ${v.meanSpeed.toFixed(3)} m/s`);
    if (s.cfl !== null) rows.push(`CFL ${s.cfl.toFixed(2)}${s.cflWarning ? ` ⚠ above ${CFL_WARNING}: dt too large for k` : ''}`);
    this.lines.replaceChildren(...rows.map((text) => this.row(text)));
    if (this.expanded) this.breakdown.replaceChildren(...s.passes.map((p) => this.row(`${p.label} ${p.ms.toFixed(3)} ms`)));
  }

  private row(text: string): HTMLElement {
    const div = this.element.ownerDocument.createElement('div');
    div.textContent = text;
    return div;
  }
}
