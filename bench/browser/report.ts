/** In-page half of `npm run report`: the sweep, the stability map, and the plots. */
import { acquireGpu, adapterLabel, type AdapterDescription } from '../../src/gpu/device.ts';
import { errorCostChart, renderToPng, stabilityMapChart, type StabilityCell } from '../../src/validation/plots.ts';
import { mapSmoothingRadius, runAdaptivePoint, runMapPoint, type AdaptivePoint, type MapPoint } from '../../src/validation/stability-map.ts';
import { planSettings, runValidation, type RunResult, type SweepPlan } from '../../src/validation/sweep.ts';

export interface SweepOutput {
  adapter: string;
  adapterDescription: AdapterDescription;
  userAgent: string;
  runs: RunResult[];
  reference: RunResult | null;
}

export async function runSweep(plan: SweepPlan): Promise<SweepOutput> {
  const gpu = await acquireGpu(navigator.gpu);
  const settings = planSettings(plan);
  const runs: RunResult[] = [];
  const started = performance.now();
  for (const [i, setting] of settings.entries()) {
    const label = `${setting.case} N=${setting.particles} k=${setting.k} dt=${setting.dt} ${setting.sort}`;
    let last = -1;
    const r = await runValidation(gpu.device, setting, (f) => {
      const pct = Math.floor(f * 4) * 25;
      if (pct !== last) {
        last = pct;
        console.log(`report: run ${i + 1}/${settings.length} ${label}: ${pct} %`);
      }
    });
    runs.push(r);
    const elapsed = (performance.now() - started) / 1000;
    console.log(
      `report: run ${i + 1}/${settings.length} ${label}: ${r.stable ? `error ${r.error?.toPrecision(3)}` : 'UNSTABLE'}, ` +
        `${r.wallPerSimSecond.toPrecision(3)} s/s, ${r.steps} steps (${elapsed.toFixed(0)} s elapsed, ~${((elapsed / (i + 1)) * (settings.length - i - 1)).toFixed(0)} s left)`,
    );
  }
  let reference: RunResult | null = null;
  if (plan.reference) {
    console.log(`report: convergence reference: dam-break N=${plan.reference.particles} adaptive dt ≤ ${plan.reference.maxDt}`);
    reference = await runValidation(gpu.device, {
      case: 'dam-break',
      particles: plan.reference.particles,
      k: plan.stiffness[plan.stiffness.length - 1],
      dt: 'adaptive',
      maxDt: plan.reference.maxDt,
      sort: 'counting',
    });
    console.log(`report: reference done: ${reference.stable ? `error ${reference.error?.toPrecision(3)}` : 'UNSTABLE'}, ${reference.steps} steps`);
  }
  gpu.device.destroy();
  return { adapter: adapterLabel(gpu.adapterDescription), adapterDescription: gpu.adapterDescription, userAgent: navigator.userAgent, runs, reference };
}

export async function runStabilityMap(config: { ks: number[]; dts: number[]; particles: number }): Promise<{ points: MapPoint[]; adaptive: AdaptivePoint[]; h: number }> {
  const gpu = await acquireGpu(navigator.gpu);
  const points: MapPoint[] = [];
  let n = 0;
  for (const k of config.ks)
    for (const dt of config.dts) {
      const p = await runMapPoint(gpu.device, k, dt, config.particles);
      points.push(p);
      console.log(`report: stability map ${++n}/${config.ks.length * config.dts.length}: k=${k} dt=${dt}: ${p.stable ? 'stable' : `unstable (${p.reason})`}`);
    }
  const adaptive: AdaptivePoint[] = [];
  for (const k of config.ks) {
    const a = await runAdaptivePoint(gpu.device, k, config.particles);
    adaptive.push(a);
    console.log(`report: adaptive at k=${k}: ${a.stepsPerSimSecond.toFixed(0)} steps per simulated second (mean dt ${a.meanDt.toExponential(2)} s)`);
  }
  gpu.device.destroy();
  return { points, adaptive, h: mapSmoothingRadius(config.particles) };
}

export function renderPlots(input: { runs: RunResult[]; map: MapPoint[]; h: number; adapter: string }): Record<string, string> {
  const dam = input.runs.filter((r) => r.setting.case === 'dam-break');
  const tank = input.runs.filter((r) => r.setting.case === 'hydrostatic');
  const cells: StabilityCell[] = input.map.map((p) => ({ k: p.k, dt: p.dt, stable: p.stable }));
  return {
    'report-dam-break.png': renderToPng(960, 540, (c) =>
      errorCostChart(c, dam, { title: `Dam break vs Martin & Moyce 1952 (${input.adapter})`, errorLabel: 'RMS of Z − Z_exp (front / a)' }),
    ),
    'report-hydrostatic.png': renderToPng(960, 540, (c) =>
      errorCostChart(c, tank, { title: `Hydrostatic tank (${input.adapter})`, errorLabel: 'relative L2 error of the pressure profile' }),
    ),
    'report-convergence.png': renderToPng(960, 540, (c) =>
      errorCostChart(c, dam, {
        title: `Dam break: difference to the finest run (${input.adapter})`,
        errorLabel: 'RMS front difference to the finest run [m]',
        error: (r) => r.details.convergence ?? null,
      }),
    ),
    'stability-map.png': renderToPng(960, 540, (c) => stabilityMapChart(c, cells, input.h, `Fixed time step: stable or not (dam break, ~1,000 particles, h = ${(1000 * input.h).toFixed(1)} mm)`)),
  };
}
