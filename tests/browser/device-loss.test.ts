/**
 * Device loss at the moments the app cannot see coming, and the Restart that follows
 * (docs/fault-drills.md): a loss while the app starts, a Restart clicked twice, what a restarted
 * app says; and a URL that gives a parameter twice. The loss after start-up is demo.test.ts's
 * ("device lost: a message and a working Restart button").
 */
import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import { countGpuObjects } from './harness/gpu-objects.ts';

const DEMO = '/tests/browser/fixtures/demo.ts';
const DRILLS = '/tests/browser/fixtures/device-loss.ts';
const FAULTS = '/tests/browser/fixtures/fault-drills.ts';

type Live = { buffers: number; textures: number };

/**
 * Installed before the page's scripts: the page's first GPU device is destroyed `delayMs` after it
 * is created, as a driver reset would, and whether the element had an app by then is recorded.
 */
function loseFirstDeviceAfter(delayMs: number): void {
  const request = GPUAdapter.prototype.requestDevice;
  let first = true;
  GPUAdapter.prototype.requestDevice = async function (this: GPUAdapter, descriptor?: GPUDeviceDescriptor) {
    const device = await request.call(this, descriptor);
    if (first) {
      first = false;
      setTimeout(() => {
        const w = window as unknown as { __lostBeforeReady: boolean };
        w.__lostBeforeReady = (document.getElementById('fluid') as unknown as { fluid?: unknown } | null)?.fluid === undefined;
        device.destroy();
      }, delayMs);
    }
    return device;
  };
}

/** The app's own report of the loss, which the test expects (every other error fails it). */
function takeLossReports(errors: string[]): string[] {
  const reports = errors.filter((e) => e.includes('GPU device was lost'));
  const others = errors.filter((e) => !e.includes('GPU device was lost'));
  errors.splice(0, errors.length, ...others);
  return reports;
}

describe('device loss while starting', () => {
  // A page of its own: the loss is installed in every document the page loads.
  const blank = usePage('/tests/browser/pages/blank.html');

  it('lost while starting (0.3 s after the device is created, while the shaders compile): the message, one working Restart', async () => {
    const p = blank();
    await p.page.evaluateOnNewDocument(loseFirstDeviceAfter, 300);
    await p.goto('/index.html?particles=1024&substeps=2');
    const shown = await p.run<string[]>(DRILLS, 'messageContaining', '#fluid', 'was lost');
    expect(shown.some((m) => m.includes('was lost'))).toBe(true);
    expect(await p.page.evaluate(() => (window as unknown as { __lostBeforeReady: boolean }).__lostBeforeReady)).toBe(true);
    // Nothing runs on the dead device: no app, no step counter.
    expect(await p.page.evaluate(() => (document.getElementById('fluid') as unknown as { fluid?: unknown }).fluid === undefined)).toBe(true);
    expect(takeLossReports(p.errors).length).toBeGreaterThan(0);
    expect(await p.run<string | null>(DEMO, 'clickMessageAction', '#fluid')).toBe('Restart');
    const restarted = await p.run<{ particles: number }>(DEMO, 'ready', '#fluid');
    expect(restarted.particles).toBeGreaterThan(500);
    expect(await p.run<boolean>(DEMO, 'stepsAdvance', '#fluid', 3)).toBe(true);
  });
});

describe('Restart', () => {
  const blank = usePage('/tests/browser/pages/blank.html');

  it('clicked twice in one task starts one app; a restarted app notes nothing the user did not set', async () => {
    const p = blank();
    await p.page.evaluateOnNewDocument(countGpuObjects);
    await p.goto('/index.html?particles=1024&substeps=2');
    const first = await p.run<{ messages: string[] }>(DEMO, 'ready', '#fluid', 4);
    expect(first.messages.filter((m) => m.includes('has no effect'))).toEqual([]);
    const running = await p.run<Live>(FAULTS, 'liveGpuObjects');
    await p.run(DRILLS, 'countReadyEvents', '#fluid');
    await p.run(DEMO, 'loseDevice', '#fluid');
    await p.run(DRILLS, 'messageContaining', '#fluid', 'was lost');
    takeLossReports(p.errors);
    expect(await p.run<string | null>(DRILLS, 'clickMessageActionTwice', '#fluid')).toBe('Restart');
    const restarted = await p.run<{ particles: number; messages: string[] }>(DEMO, 'ready', '#fluid', 4);
    expect(restarted.particles).toBeGreaterThan(500);
    expect(await p.run<number>(DRILLS, 'readyEvents')).toBe(1);
    // One app's buffers and textures, as before the loss (the lost device's were freed with its app).
    expect(await p.run<Live>(FAULTS, 'liveGpuObjects')).toEqual(running);
    expect(restarted.messages.filter((m) => m.includes('has no effect'))).toEqual([]);
  });
});

describe('a parameter given twice', () => {
  const twice = usePage('/index.html?particles=1024&scene=dam-break&scene=hydrostatic&paused=1');

  it('is named, with the value that is used (the last)', async () => {
    const p = twice();
    const r = await p.run<{ messages: string[] }>(DEMO, 'ready', '#fluid');
    expect(r.messages).toContain('"scene" is given 2 times (scene=dam-break, scene=hydrostatic): scene=hydrostatic is used.');
    expect(await p.page.evaluate(() => (document.getElementById('fluid') as unknown as { params: { scene: string } }).params.scene)).toBe('hydrostatic');
  });
});
