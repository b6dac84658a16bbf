import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';

const FIXTURE = '/tests/browser/fixtures/validation.ts';
const DEMO = '/tests/browser/fixtures/demo.ts';

type Run = { stable: boolean; error: number | null; details: Record<string, number>; particles: number; steps: number; simTime: number };

/**
 * The validation cases of the report, run coarse, each within a band around what it measures
 * (bench/results/report-*.md). The bands are generous, several times the measured error, so that
 * a different adapter or seed passes, while broken physics does not: a dam break without pressure
 * (the column just falls and slides) or with a wrong kernel factor misses the experiment's front
 * by Z ≳ 1, and a tank whose pressure force were off by the factor 2 of the symmetrised force
 * (see forceSoundSpeed2) has a gradient ratio near 0.5 or 2.
 */
describe('validation cases (coarse)', () => {
  const page = usePage();

  it('a dam break of ~2,000 particles follows Martin & Moyce: RMS of Z − Z_exp ≤ 0.3', async () => {
    const r = await page().run<Run>(FIXTURE, 'validationRun', { case: 'dam-break', particles: 2048, k: 20, dt: 'adaptive', sort: 'counting' });
    console.log(`coarse dam break: ${r.particles} particles, ${r.steps} steps to t = ${r.simTime.toFixed(3)} s, ${JSON.stringify(r.details)}`);
    expect(r.stable).toBe(true);
    // The run reaches T = 3.4, past the last measured point: all the experiment's points up to there.
    expect(r.details.points).toBeGreaterThanOrEqual(8);
    expect(r.error).not.toBeNull();
    expect(r.error!).toBeLessThanOrEqual(0.3);
  });

  it('a still tank of ~1,000 particles has the hydrostatic pressure: L2 ≤ 0.3, gradient ratio 0.9 … 1.4', async () => {
    const r = await page().run<Run>(FIXTURE, 'validationRun', { case: 'hydrostatic', particles: 1024, k: 20, dt: 'adaptive', sort: 'counting' });
    console.log(`coarse hydrostatic tank: ${r.particles} particles, ${r.steps} steps to t = ${r.simTime.toFixed(3)} s, ${JSON.stringify(r.details)}`);
    expect(r.stable).toBe(true);
    expect(r.details.samples).toBeGreaterThanOrEqual(20);
    expect(r.details.pressureL2).toBeLessThanOrEqual(0.3);
    expect(r.details.gradientRatio).toBeGreaterThanOrEqual(0.9);
    expect(r.details.gradientRatio).toBeLessThanOrEqual(1.4);
    // Residual motion: the still water is still (a dam break moves at ~1 m/s).
    expect(r.details.meanSpeed).toBeLessThan(0.05);
  });
});

describe('the overlay shows the live error of scenes with a reference', () => {
  describe('dam break', () => {
    const page = usePage('/index.html?scene=dam-break&particles=2048&realtime=0&substeps=20');
    it('front Z against the experiment at the current T', async () => {
      const text = await page().run<string>(DEMO, 'overlayText', '#fluid', 'Martin & Moyce: \\d');
      const m = /front Z = x\/a ([\d.]+) at T = ([\d.]+); Martin & Moyce: ([\d.]+)/.exec(text);
      console.log(`overlay: ${m?.[0] ?? text}`);
      expect(m).not.toBeNull();
      const [Z, T, experimentZ] = m!.slice(1).map(Number);
      expect(T).toBeGreaterThan(0);
      // The same comparison as the report's, at one instant: within the test's band above, ±0.3 doubled.
      expect(Math.abs(Z - experimentZ)).toBeLessThan(0.6);
    });
  });

  describe('hydrostatic tank', () => {
    const page = usePage('/index.html?scene=hydrostatic&particles=2048&realtime=0&substeps=20');
    it('the pressure profile error and the gradient ratio', async () => {
      const text = await page().run<string>(DEMO, 'overlayText', '#fluid', '∇p ratio \\d');
      const m = /p\/2 vs ρ0 g \(H − y\) now: error ([\d.]+) %, ∇p ratio ([\d.]+)/.exec(text);
      console.log(`overlay: ${m?.[0] ?? text}`);
      expect(m).not.toBeNull();
      const [errorPct, ratio] = m!.slice(1).map(Number);
      // One instant of a column that rings at first (the report averages over periods): a wide band.
      expect(errorPct).toBeLessThan(100);
      expect(ratio).toBeGreaterThan(0.5);
      expect(ratio).toBeLessThan(2);
    });
  });
});
