import { CFL_WARNING } from './cfl-warning.ts';
import type { FrameStats } from './app-events.ts';
import type { LiveBodies } from './live-validation.ts';
import { RollingMedian } from './median.ts';
import { DIVERGENCE_DENSE_RATIO } from '../physics/dfsph.ts';
import { DECOMPRESSION_RATE } from '../physics/decompression.ts';

const pct = (x: number) => `${(100 * x).toFixed(2)} %`;

/**
 * Above this compression the overlay warns of a dense start: DFSPH's divergence solve then leaves
 * the particle to its density solve (DIVERGENCE_DENSE_RATIO), and both incompressible solvers
 * expand it at their capped rate (src/physics/decompression.ts).
 */
const DENSE_START_WARNING = DIVERGENCE_DENSE_RATIO - 1;
const SOLVER_NAMES: Record<FrameStats['solver'], string> = { wcsph: 'WCSPH', dfsph: 'DFSPH', pbf: 'PBF' };

/** DFSPH and PBF have no speed of sound: their "sound" limit is the flow's CFL limit λ h/|v|max. */
const limitName = (s: FrameStats) => (s.solver !== 'wcsph' && s.limitedBy === 'sound' ? 'flow speed' : s.limitedBy);

/** Frames the frame time's median is taken over: one slow frame (a rebuild, a compile) does not show as the frame rate. */
const FRAME_WINDOW = 15;
/** An overlay in an element smaller than this [CSS px] starts collapsed (an iframe in a course page). */
const SMALL_WIDTH = 720;
const SMALL_HEIGHT = 480;
/** Where the user's choice to collapse or expand is kept across reloads and instances. */
const STORAGE_KEY = 'sph-fluid:stats-collapsed';

function storedCollapsed(): boolean | null {
  try {
    const v = globalThis.localStorage?.getItem(STORAGE_KEY);
    return v === null || v === undefined ? null : v === '1';
  } catch {
    return null; // storage blocked (sandboxed iframe, privacy mode): the choice lasts for the page
  }
}

/**
 * The statistics overlay: a summary line with a toggle that collapses the rest (the choice is
 * kept), one line per figure, and the per-pass breakdown on demand (click the figures).
 */
export class StatsOverlay {
  readonly element: HTMLElement;
  private readonly toggle: HTMLButtonElement;
  private readonly summary: HTMLElement;
  private readonly lines: HTMLElement;
  private readonly breakdown: HTMLElement;
  private expanded = false;
  private collapsed: boolean | null = storedCollapsed();
  private readonly frameMs = new RollingMedian(FRAME_WINDOW);
  /** Said after the particle count, e.g. that it was fitted to the device (src/app/element-fit.ts). */
  countNote: string | null = null;

  constructor(doc: Document) {
    this.element = doc.createElement('div');
    this.element.className = 'sph-stats';
    const head = doc.createElement('div');
    head.className = 'sph-stats-head';
    this.toggle = doc.createElement('button');
    this.toggle.type = 'button';
    this.toggle.className = 'sph-stats-toggle';
    this.summary = doc.createElement('span');
    this.summary.className = 'sph-stats-summary';
    this.summary.textContent = 'stats';
    head.append(this.toggle, this.summary);
    this.lines = doc.createElement('div');
    this.lines.className = 'sph-stats-lines';
    this.lines.title = 'click for the per-pass GPU times';
    this.breakdown = doc.createElement('div');
    this.breakdown.className = 'sph-breakdown';
    this.breakdown.hidden = true;
    this.element.append(head, this.lines, this.breakdown);
    head.addEventListener('click', () => this.setCollapsed(!this.isCollapsed, true));
    this.lines.addEventListener('click', () => {
      this.expanded = !this.expanded;
      this.breakdown.hidden = !this.expanded;
    });
    this.render();
  }

  /** Collapsed: the user's last choice, else collapsed in a small element. */
  get isCollapsed(): boolean {
    if (this.collapsed !== null) return this.collapsed;
    const host = this.element.parentElement;
    return host !== null && host.clientWidth > 0 && (host.clientWidth < SMALL_WIDTH || host.clientHeight < SMALL_HEIGHT);
  }

  setCollapsed(collapsed: boolean, remember = false): void {
    this.collapsed = collapsed;
    if (remember)
      try {
        globalThis.localStorage?.setItem(STORAGE_KEY, collapsed ? '1' : '0');
      } catch {
        // see storedCollapsed
      }
    this.render();
  }

  /** Forgets the frame times and scene lines of the previous scene or run. */
  reset(): void {
    this.frameMs.clear();
    this.lines.replaceChildren();
    this.breakdown.replaceChildren();
  }

  update(s: FrameStats): void {
    if (s.frameMs > 0) this.frameMs.push(s.frameMs);
    const frameMs = this.frameMs.value;
    const fps = frameMs > 0 ? 1000 / frameMs : 0;
    const rate = frameMs > 0 ? `${fps >= 100 ? fps.toFixed(0) : fps.toPrecision(3)} fps · frame ${frameMs >= 100 ? frameMs.toFixed(0) : frameMs.toFixed(1)} ms` : 'first frames';
    this.summary.textContent = `${rate} · ${s.particles.toLocaleString('en')} particles${this.countNote ? ` (${this.countNote})` : ''}`;
    const rows = [
      `${s.stepsPerFrame} steps/frame · frame time: median of the last ${FRAME_WINDOW} frames`,
      `step ${s.stepMs !== null ? `${s.stepMs.toFixed(2)} ms` : '–'} · render ${s.renderMs !== null ? `${s.renderMs.toFixed(2)} ms` : '–'} (GPU)`,
      `t = ${s.simTime.toFixed(3)} s · ${s.speed > 0 ? `${s.speed >= 0.995 ? 'real time' : `×${s.speed.toPrecision(2)} real time`}` : ''}`,
      `${SOLVER_NAMES[s.solver]} · dt = ${(s.dt * 1000).toPrecision(3)} ms${s.limitedBy ? ` (adaptive, ${limitName(s)} limit)` : ' (fixed)'}`,
    ];
    if (s.solves) {
      const { divergence: dv, density: rho } = s.solves;
      const capped = dv.unconvergedSteps + rho.unconvergedSteps;
      rows.push(`solver iterations: divergence ${dv.iterations} (error ${pct(dv.error)}), density ${rho.iterations} (error ${pct(rho.error)})${capped > 0 ? ` · ${capped} ${capped === 1 ? 'solve' : 'solves'} stopped by the iteration limit` : ''}`);
    }
    if (s.constraintIterations !== null) rows.push(`constraint iterations: ${s.constraintIterations} a step (λ, then the position corrections)`);
    if (s.fluid) {
      rows.push(`max speed ${s.fluid.maxSpeed.toFixed(2)} m/s`);
      rows.push(`density error: max ${pct(s.fluid.maxCompression)} (compression), mean |Δρ|/ρ0 ${pct(s.fluid.meanDeviation)} (free surface included)`);
      if (s.solver !== 'wcsph' && s.fluid.maxCompression > DENSE_START_WARNING)
        rows.push(`⚠ compressed by more than ${pct(DENSE_START_WARNING)}: ${SOLVER_NAMES[s.solver]} takes back at most ${pct(DECOMPRESSION_RATE * 1e-3)} of ρ0 a millisecond`);
      if (s.fluid.nonFinite > 0) rows.push(`⚠ ${s.fluid.nonFinite} particles NaN/∞`);
    }
    if (s.escaped > 0) rows.push(`⚠ ${s.escaped} particles put back into the tank`);
    const v = s.validation;
    if (v?.kind === 'dam-break')
      rows.push(`front Z = x/a ${v.Z.toFixed(2)} at T = ${v.T.toFixed(2)}; Martin & Moyce: ${v.experimentZ !== null ? v.experimentZ.toFixed(2) : 'not measured at this T'}`);
    if (v?.kind === 'hydrostatic')
      rows.push(`p/2 vs ρ0 g (H − y) now: error ${pct(v.pressureL2)}, ∇p ratio ${v.gradientRatio.toFixed(2)}, density max ${pct(v.densityMax)} / mean ${pct(v.densityMean)}, mean speed ${v.meanSpeed.toFixed(3)} m/s`);
    if (v?.kind === 'bodies') rows.push(...bodyRows(v));
    if (s.cfl !== null) rows.push(`CFL ${s.cfl.toFixed(2)}${s.cflWarning ? ` ⚠ above ${CFL_WARNING}: dt too large for k` : ''}`);
    this.lines.replaceChildren(...rows.map((text) => this.row(text)));
    if (this.expanded) this.breakdown.replaceChildren(...s.passes.map((p) => this.row(`${p.label} ${p.ms.toFixed(3)} ms`)));
    this.render();
  }

  private render(): void {
    const collapsed = this.isCollapsed;
    this.element.classList.toggle('sph-collapsed', collapsed);
    this.lines.hidden = collapsed;
    this.breakdown.hidden = collapsed || !this.expanded;
    this.toggle.textContent = collapsed ? '▸' : '▾';
    this.toggle.setAttribute('aria-expanded', String(!collapsed));
    this.toggle.setAttribute('aria-label', collapsed ? 'show the statistics' : 'hide the statistics');
  }

  private row(text: string): HTMLElement {
    const div = this.element.ownerDocument.createElement('div');
    div.textContent = text;
    return div;
  }
}

/** The bodies' rows: a fixed body's load and torque from the fluid, the load's history as a sparkline; a free body's height, speed, |F| and |τ|. */
function bodyRows(v: LiveBodies): string[] {
  const bars = '▁▂▃▄▅▆▇█';
  const top = Math.max(v.peak, 1e-9);
  const spark = v.history.map((f) => bars[Math.min(bars.length - 1, Math.floor((f / top) * bars.length))]).join('');
  return v.bodies.map((b, k) =>
    b.fixed
      ? `${b.label}: force of the water (${b.force.map((f) => f.toFixed(3)).join(', ')}) N, torque (${b.torque.map((t) => t.toFixed(4)).join(', ')}) N·m${k === 0 ? ` ${spark} peak ${v.peak.toFixed(3)} N` : ''}`
      : `${b.label}: height ${(100 * b.height).toFixed(1)} cm, speed ${b.speed.toFixed(2)} m/s, force of the water ${Math.hypot(...b.force).toFixed(3)} N, torque ${Math.hypot(...b.torque).toFixed(4)} N·m`,
  );
}
