/** bench.html: the report's sweep on the visitor's own GPU, with Chart.js plots and a JSON download. */
import type { Chart } from 'chart.js';
import { acquireGpu, adapterLabel } from '../gpu/device.ts';
import { errorCostChart, settingLabel } from '../validation/plots.ts';
import { runValidation, type RunResult } from '../validation/sweep.ts';
import { planSettings, type SweepPlan, type ValidationCase } from '../validation/plan.ts';
import { errorText } from './error-text.ts';

const PRESETS: Record<string, { particles: string; stiffness: string; timesteps: string }> = {
  quick: { particles: '1000, 4096', stiffness: '20, 225', timesteps: 'adaptive' },
  standard: { particles: '1000, 4096, 13824, 32768', stiffness: '20, 225', timesteps: '0.0001, adaptive' },
  large: { particles: '4096, 32768, 110592, 262144', stiffness: '225', timesteps: '0.00005, adaptive' },
};

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const preset = $<HTMLSelectElement>('preset');
const status = $<HTMLDivElement>('status');
const progress = $<HTMLProgressElement>('progress');
const run = $<HTMLButtonElement>('run');
const download = $<HTMLButtonElement>('download');
const charts: Chart[] = [];
let results: { adapter: string; date: string; userAgent: string; runs: RunResult[] } | null = null;

function applyPreset(): void {
  const p = PRESETS[preset.value];
  $<HTMLInputElement>('particles').value = p.particles;
  $<HTMLInputElement>('stiffness').value = p.stiffness;
  $<HTMLInputElement>('timesteps').value = p.timesteps;
}
preset.addEventListener('change', applyPreset);
applyPreset();

/** A comma-separated list of positive numbers (or 'adaptive' where allowed), with a message naming the field. */
function parseList(id: string, allowAdaptive: boolean): (number | 'adaptive')[] {
  const raw = $<HTMLInputElement>(id).value.split(',').map((s) => s.trim()).filter(Boolean);
  if (raw.length === 0) throw new Error(`${id}: give at least one value`);
  return raw.map((s) => {
    if (allowAdaptive && s === 'adaptive') return 'adaptive';
    const v = Number(s);
    if (!(v > 0) || !Number.isFinite(v)) throw new Error(`${id}: "${s}" is not a positive number${allowAdaptive ? " or 'adaptive'" : ''}`);
    return v;
  });
}

function draw(runs: RunResult[]): void {
  for (const c of charts.splice(0)) c.destroy();
  charts.push(
    errorCostChart($('dam-chart'), runs.filter((r) => r.setting.case === 'dam-break'), { title: 'Dam break vs Martin & Moyce 1952', errorLabel: 'RMS of Z − Z_exp' }),
    errorCostChart($('tank-chart'), runs.filter((r) => r.setting.case === 'hydrostatic'), { title: 'Hydrostatic tank', errorLabel: 'relative L2 error of the pressure profile' }),
  );
  const rows = runs.map(
    (r) =>
      `<tr><td style="text-align:left">${r.setting.case}</td><td style="text-align:left">${settingLabel(r)}</td><td>${r.particles}</td><td>${r.stable ? r.error?.toPrecision(3) : 'unstable'}</td><td>${r.wallPerSimSecond.toPrecision(3)}</td><td>${r.gpuMsPerStep?.toFixed(2) ?? '–'}</td><td>${r.particleStepsPerSecond.toExponential(2)}</td></tr>`,
  );
  $('table').innerHTML = `<tr><th>case</th><th>setting</th><th>particles</th><th>error</th><th>wall s / sim s</th><th>GPU ms/step</th><th>particle-steps/s</th></tr>${rows.join('')}`;
}

run.addEventListener('click', async () => {
  run.disabled = true;
  download.disabled = true;
  status.className = '';
  try {
    const cases: ValidationCase[] = [];
    if ($<HTMLInputElement>('dam').checked) cases.push('dam-break');
    if ($<HTMLInputElement>('tank').checked) cases.push('hydrostatic');
    if (cases.length === 0) throw new Error('choose at least one case');
    const plan: SweepPlan = {
      cases,
      particles: parseList('particles', false) as number[],
      stiffness: parseList('stiffness', false) as number[],
      timeSteps: parseList('timesteps', true),
      bitonicAt: [],
    };
    const gpu = await acquireGpu(navigator.gpu);
    const settings = planSettings(plan);
    const runs: RunResult[] = [];
    results = { adapter: adapterLabel(gpu.adapterDescription), date: new Date().toISOString(), userAgent: navigator.userAgent, runs };
    for (const [i, setting] of settings.entries()) {
      const label = `${setting.case}, ${setting.particles} particles, k = ${setting.k}, dt = ${setting.dt}`;
      const r = await runValidation(gpu.device, setting, (f) => {
        progress.value = (i + f) / settings.length;
        status.textContent = `run ${i + 1}/${settings.length}: ${label} — ${(100 * f).toFixed(0)} %`;
      });
      runs.push(r);
      draw(runs);
    }
    progress.value = 1;
    status.textContent = `done: ${runs.length} runs on ${results.adapter}`;
    download.disabled = false;
    gpu.device.destroy();
  } catch (error) {
    status.className = 'error';
    status.textContent = errorText(error);
    console.error(error);
  } finally {
    run.disabled = false;
  }
});

download.addEventListener('click', () => {
  if (!results) return;
  const blob = new Blob([JSON.stringify(results, null, 2)], { type: 'application/json' });
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = `sph-accuracy-cost-${new Date().toISOString().slice(0, 10)}.json`;
  a.click();
  URL.revokeObjectURL(a.href);
});
