import {
  Chart,
  Legend,
  LinearScale,
  LineController,
  LineElement,
  LogarithmicScale,
  PointElement,
  ScatterController,
  Title,
  Tooltip,
  type ChartDataset,
} from 'chart.js';
import type { RunResult } from './sweep.ts';
import { solverOfSetting } from './plan.ts';
import { PARAMS } from '../params/schema.ts';
import { SOLVERS, type Solver } from '../physics/solvers.ts';

/**
 * Plots of the report and of bench.html, drawn with Chart.js (no hand-written chart code): error
 * against run time per setting with the Pareto front, and the stability map.
 */
Chart.register(ScatterController, LineController, LineElement, PointElement, LinearScale, LogarithmicScale, Legend, Title, Tooltip);

const COLORS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#17becf', '#393b79', '#e7969c', '#637939', '#fdae6b', '#9c9ede'];

/** How each solver's settings and its Pareto front are drawn: point shape, line dash, the front's colour. */
const SOLVER_STYLE: Record<Solver, { point: 'circle' | 'triangle' | 'rect'; dash: number[]; front: string }> = {
  wcsph: { point: 'circle', dash: [], front: '#000' },
  dfsph: { point: 'triangle', dash: [8, 3], front: '#777' },
  pbf: { point: 'rect', dash: [2, 2], front: '#c00' },
};

/** The run's pressure solver (WCSPH unless the setting asks for another). */
export function solverOfRun(r: RunResult): Solver {
  return solverOfSetting(r.setting);
}

const formatMs = (seconds: number) => Number((1000 * seconds).toPrecision(3)).toString();

export function settingLabel(r: RunResult): string {
  if (solverOfRun(r) === 'dfsph') {
    const o = r.setting.overrides!;
    return `DFSPH, η = ${o.eta ?? PARAMS.eta.default} %, η_v = ${o.etav ?? PARAMS.etav.default} %`;
  }
  if (solverOfRun(r) === 'pbf') {
    const o = r.setting.overrides!;
    const vorticity = o.vorticity ?? PARAMS.vorticity.default;
    return `PBF, ${o.pbfiter ?? PARAMS.pbfiter.default} it., dt ≤ ${formatMs(r.setting.maxDt ?? PARAMS.dt.default)} ms${vorticity > 0 ? `, vort. ${vorticity}` : ', no vort.'}`;
  }
  const dt = r.setting.dt === 'adaptive' ? 'adaptive dt' : `dt = ${r.setting.dt} s`;
  return `k = ${r.setting.k}, ${dt}${r.setting.sort === 'bitonic' ? ', bitonic' : ''}`;
}

/** The runs no other run beats in both error and cost (lower is better for both). */
export function paretoFront<T>(points: readonly T[], cost: (p: T) => number, error: (p: T) => number): T[] {
  const sorted = [...points].filter((p) => Number.isFinite(cost(p)) && Number.isFinite(error(p))).sort((a, b) => cost(a) - cost(b));
  const front: T[] = [];
  let best = Infinity;
  for (const p of sorted)
    if (error(p) < best) {
      front.push(p);
      best = error(p);
    }
  return front;
}

export interface ErrorCostOptions {
  readonly title: string;
  readonly errorLabel: string;
  /** Which error of a run to plot (default: its error). */
  readonly error?: (r: RunResult) => number | null;
}

/** Error against wall time per simulated second, log-log, one line per setting (points: resolutions), the Pareto front dashed. */
export function errorCostChart(canvas: HTMLCanvasElement, runs: readonly RunResult[], options: ErrorCostOptions): Chart {
  const errorOf = options.error ?? ((r: RunResult) => r.error);
  const usable = runs.filter((r) => r.stable && errorOf(r) !== null && Number.isFinite(errorOf(r)!));
  const bySetting = new Map<string, RunResult[]>();
  for (const r of usable) bySetting.set(settingLabel(r), [...(bySetting.get(settingLabel(r)) ?? []), r]);
  const datasets: ChartDataset<'line', { x: number; y: number; particles: number }[]>[] = [...bySetting].map(([label, list], i) => ({
    label,
    data: list.sort((a, b) => a.particles - b.particles).map((r) => ({ x: r.wallPerSimSecond, y: errorOf(r)!, particles: r.particles })),
    borderColor: COLORS[i % COLORS.length],
    backgroundColor: COLORS[i % COLORS.length],
    borderDash: SOLVER_STYLE[solverOfRun(list[0])].dash,
    pointStyle: SOLVER_STYLE[solverOfRun(list[0])].point,
    pointRadius: 4,
    showLine: true,
  }));
  // One Pareto front per solver (SOLVER_STYLE's colour).
  for (const solver of SOLVERS) {
    const front = paretoFront(usable.filter((r) => solverOfRun(r) === solver), (r) => r.wallPerSimSecond, (r) => errorOf(r)!);
    if (front.length === 0) continue;
    datasets.push({
      label: `Pareto front ${solver.toUpperCase()}`,
      data: front.map((r) => ({ x: r.wallPerSimSecond, y: errorOf(r)!, particles: r.particles })),
      borderColor: SOLVER_STYLE[solver].front,
      backgroundColor: 'rgba(0,0,0,0)',
      borderDash: [6, 4],
      pointRadius: 9,
      pointStyle: 'circle',
      borderWidth: 1.5,
      showLine: true,
    });
  }
  return new Chart(canvas, {
    type: 'line',
    data: { datasets },
    options: {
      animation: false,
      responsive: false,
      devicePixelRatio: 1,
      parsing: false,
      plugins: {
        title: { display: true, text: options.title },
        legend: { position: 'right' },
        tooltip: {
          callbacks: {
            label: (item) => {
              const d = item.raw as { x: number; y: number; particles: number };
              return `${item.dataset.label}: ${d.particles} particles, ${d.x.toPrecision(3)} s/s, error ${d.y.toPrecision(3)}`;
            },
          },
        },
      },
      scales: {
        x: { type: 'logarithmic', title: { display: true, text: 'wall time per simulated second [s/s] (lower is faster)' } },
        y: { type: 'logarithmic', title: { display: true, text: options.errorLabel } },
      },
    },
  });
}

export interface StabilityCell {
  readonly k: number;
  readonly dt: number;
  readonly stable: boolean;
}

/** The stability map of fixed stepping over (k, dt), with the CFL bound dt = 0.4 h/√k drawn over it. */
export function stabilityMapChart(canvas: HTMLCanvasElement, cells: readonly StabilityCell[], h: number, title: string): Chart {
  const ks = [...new Set(cells.map((c) => c.k))].sort((a, b) => a - b);
  const dts = [...new Set(cells.map((c) => c.dt))].sort((a, b) => a - b);
  const bound = ks.flatMap((k, i) => {
    const pts = [{ x: k, y: (0.4 * h) / Math.sqrt(k) }];
    // A finer line between the measured k.
    if (i + 1 < ks.length) for (let f = 1; f < 8; f++) {
      const kk = k * Math.pow(ks[i + 1] / k, f / 8);
      pts.push({ x: kk, y: (0.4 * h) / Math.sqrt(kk) });
    }
    return pts;
  });
  return new Chart(canvas, {
    type: 'scatter',
    data: {
      datasets: [
        { label: 'stable', data: cells.filter((c) => c.stable).map((c) => ({ x: c.k, y: c.dt })), backgroundColor: '#2ca02c', pointRadius: 7, pointStyle: 'circle' },
        { label: 'unstable', data: cells.filter((c) => !c.stable).map((c) => ({ x: c.k, y: c.dt })), backgroundColor: '#d62728', pointRadius: 7, pointStyle: 'crossRot', borderColor: '#d62728', borderWidth: 2 },
        // A scatter dataset drawn as a line (showLine): the bound.
        { label: 'CFL bound dt = 0.4 h/√k', data: bound, borderColor: '#000', borderDash: [6, 4], pointRadius: 0, showLine: true },
      ],
    },
    options: {
      animation: false,
      responsive: false,
      devicePixelRatio: 1,
      plugins: { title: { display: true, text: title }, legend: { position: 'right' } },
      // Ticks at the measured k and dt (a log axis's own ticks leave some of them unlabelled).
      scales: {
        x: { type: 'logarithmic', title: { display: true, text: 'stiffness k [m²/s²]' }, afterBuildTicks: (axis) => (axis.ticks = ks.map((value) => ({ value }))), ticks: { callback: (v) => String(v) } },
        y: { type: 'logarithmic', title: { display: true, text: 'fixed time step dt [s]' }, afterBuildTicks: (axis) => (axis.ticks = dts.map((value) => ({ value }))), ticks: { callback: (v) => Number(v).toPrecision(2) } },
      },
    },
  });
}

/** A chart drawn off-screen and returned as a PNG data URL (for the report's images). */
export function renderToPng(width: number, height: number, draw: (canvas: HTMLCanvasElement) => Chart): string {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d')!;
  // A white background: PNGs are shown on white and dark pages alike.
  const chart = draw(canvas);
  ctx.save();
  ctx.globalCompositeOperation = 'destination-over';
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, width, height);
  ctx.restore();
  const url = canvas.toDataURL('image/png');
  chart.destroy();
  return url;
}
