/** In-page half of `npm run report`: the sweep, the stability map, and the plots. */
import { acquireGpu, adapterLabel, type AdapterDescription } from '../../src/gpu/device.ts';
import { errorCostChart, renderToPng, stabilityMapChart, type StabilityCell } from '../../src/validation/plots.ts';
import { mapSmoothingRadius, runAdaptivePoint, runMapPoint, type AdaptivePoint, type MapPoint } from '../../src/validation/stability-map.ts';
import { runValidation, type RunResult, type RunSetting } from '../../src/validation/sweep.ts';

let gpu: Awaited<ReturnType<typeof acquireGpu>> | undefined;

async function device(): Promise<GPUDevice> {
  gpu ??= await acquireGpu(navigator.gpu);
  return gpu.device;
}

/** The adapter this page runs on. */
export async function describe(): Promise<{ adapter: string; adapterDescription: AdapterDescription; userAgent: string }> {
  await device();
  return { adapter: adapterLabel(gpu!.adapterDescription), adapterDescription: gpu!.adapterDescription, userAgent: navigator.userAgent };
}

/** One run of the sweep (the Node side loops over the settings, so no single call lasts long). */
export async function runOne(input: { setting: RunSetting; label: string }): Promise<RunResult> {
  let last = -1;
  return runValidation(await device(), input.setting, (f) => {
    const pct = Math.floor(f * 4) * 25;
    if (pct !== last) {
      last = pct;
      console.log(`report: ${input.label}: ${pct} %`);
    }
  });
}

/** One row (one k) of the stability map, and the adaptive step's cost at that k. */
export async function runStabilityRow(config: { k: number; dts: number[]; particles: number }): Promise<{ points: MapPoint[]; adaptive: AdaptivePoint; h: number }> {
  const d = await device();
  const points: MapPoint[] = [];
  for (const dt of config.dts) {
    const p = await runMapPoint(d, config.k, dt, config.particles);
    points.push(p);
    console.log(`report: stability map k=${config.k} dt=${dt}: ${p.stable ? 'stable' : `unstable (${p.reason})`}`);
  }
  const adaptive = await runAdaptivePoint(d, config.k, config.particles);
  console.log(`report: adaptive at k=${config.k}: ${adaptive.stepsPerSimSecond.toFixed(0)} steps per simulated second (mean dt ${adaptive.meanDt.toExponential(2)} s)`);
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
