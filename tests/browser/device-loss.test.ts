/**
 * Device loss at the moments the app cannot see coming, and the Restart that follows
 * (docs/fault-drills.md): a loss while the app starts, a Restart clicked twice, what a restarted
 * app says; and a URL that gives a parameter twice. The loss after start-up is demo.test.ts's
 * ("device lost: a message and a working Restart button").
 */
import { describe, expect, it, onTestFinished } from 'vitest';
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

/**
 * Installed before the page's scripts: the device is lost at `moment` — as the adapter hands it
 * over (requested and lost before the app sees it), right after the first frame is submitted, or
 * 0.3 s into a Restart (the second device the page creates, after the test's own loss of the first).
 */
function loseDeviceAt(moment: 'request' | 'first-frame' | 'restart'): void {
  const request = GPUAdapter.prototype.requestDevice;
  let devices = 0;
  GPUAdapter.prototype.requestDevice = async function (this: GPUAdapter, descriptor?: GPUDeviceDescriptor) {
    const device = await request.call(this, descriptor);
    devices++;
    if (moment === 'request' && devices === 1) device.destroy();
    if (moment === 'restart' && devices === 2)
      setTimeout(() => {
        device.destroy();
        (window as unknown as { __restartLost: boolean }).__restartLost = true;
      }, 300);
    if (moment === 'first-frame' && devices === 1) {
      const create = device.createCommandEncoder.bind(device);
      let lost = false;
      device.createCommandEncoder = (d?: GPUCommandEncoderDescriptor) => {
        // The frame's encoder is made, encoded and submitted in one task: lost just after.
        if (d?.label === 'frame' && !lost) {
          lost = true;
          setTimeout(() => device.destroy(), 0);
        }
        return create(d);
      };
    }
    return device;
  };
}

describe('device loss at each moment', () => {
  const blank = usePage('/tests/browser/pages/blank.html');

  for (const moment of ['request', 'first-frame', 'restart'] as const)
    it(`lost ${moment === 'request' ? 'as the device is handed over' : moment === 'first-frame' ? 'right after the first frame' : 'during a Restart'}: the message, and a Restart that works`, async () => {
      const p = blank();
      // The page is shared by these drills: each takes its own fault away again.
      const fault = await p.page.evaluateOnNewDocument(loseDeviceAt, moment);
      onTestFinished(() => p.page.removeScriptToEvaluateOnNewDocument(fault.identifier));
      await p.goto('/index.html?particles=1024&substeps=2');
      if (moment === 'restart') {
        await p.run(DEMO, 'ready', '#fluid', 2);
        await p.run(DEMO, 'loseDevice', '#fluid');
        await p.run(DRILLS, 'messageContaining', '#fluid', 'was lost');
        takeLossReports(p.errors);
        expect(await p.run<string | null>(DEMO, 'clickMessageAction', '#fluid')).toBe('Restart');
        await p.page.waitForFunction(() => (window as unknown as { __restartLost?: boolean }).__restartLost === true, { timeout: 60_000 });
      }
      const shown = await p.run<string[]>(DRILLS, 'messageContaining', '#fluid', 'was lost');
      expect(shown.filter((m) => m.includes('was lost'))).toHaveLength(1);
      expect(takeLossReports(p.errors).length).toBeGreaterThan(0);
      expect(await p.run<string | null>(DEMO, 'clickMessageAction', '#fluid')).toBe('Restart');
      const restarted = await p.run<{ particles: number; messages: string[] }>(DEMO, 'ready', '#fluid');
      expect(restarted.particles).toBeGreaterThan(500);
      expect(restarted.messages.filter((m) => m.includes('was lost'))).toEqual([]);
      expect(await p.run<boolean>(DEMO, 'stepsAdvance', '#fluid', 3)).toBe(true);
    });
});

describe('device loss while a change compiles', () => {
  const page = usePage('/index.html?particles=1024&substeps=2');

  it('a colour and a view that compile when the device goes: the message, no uncaught rejection', async () => {
    const p = page();
    await p.run(DEMO, 'ready', '#fluid', 2);
    // Set as attributes (as a course page's script would): the element applies them without
    // anyone waiting. Both need pipelines not built yet; the device goes in the same task.
    await p.page.evaluate(() => {
      const el = document.getElementById('fluid') as unknown as HTMLElement & { fluid: { gpuContext: { device: GPUDevice } } };
      const device = el.fluid.gpuContext.device;
      el.setAttribute('color', 'pressure');
      el.setAttribute('view', 'normals');
      device.destroy();
    });
    await p.run(DRILLS, 'messageContaining', '#fluid', 'was lost');
    // Time for a rejection no one waited for to surface (the compile fails at once on a lost device).
    await new Promise((r) => setTimeout(r, 1000));
    takeLossReports(p.errors);
    expect(p.errors.filter((e) => /Uncaught|OperationError|Instance reference/.test(e))).toEqual([]);
    expect(await p.run<string | null>(DEMO, 'clickMessageAction', '#fluid')).toBe('Restart');
    expect((await p.run<{ particles: number }>(DEMO, 'ready', '#fluid')).particles).toBeGreaterThan(500);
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

/**
 * Installed before the page's scripts: the device is made with WebGPU's default storage limits
 * (128 MiB a binding), not the adapter's, as a small GPU would have them.
 */
function defaultStorageLimits(): void {
  const request = GPUAdapter.prototype.requestDevice;
  GPUAdapter.prototype.requestDevice = function (this: GPUAdapter, descriptor?: GPUDeviceDescriptor) {
    const requiredLimits = { ...(descriptor?.requiredLimits ?? {}) };
    delete requiredLimits.maxStorageBufferBindingSize;
    delete requiredLimits.maxBufferSize;
    return request.call(this, { ...descriptor, requiredLimits });
  };
}

describe('too many particles for the device', () => {
  const blank = usePage('/tests/browser/pages/blank.html');

  it('names the value of particles that fits and what it fills, and that value starts', async () => {
    const p = blank();
    await p.page.evaluateOnNewDocument(defaultStorageLimits);
    await p.goto('/index.html?particles=2000000&paused=1');
    await p.run(DEMO, 'ready', '#fluid', 0);
    const card = await p.run<{ text: string | null }>('/tests/browser/fixtures/first-use.ts', 'card', '#fluid');
    console.log(`capacity: ${card.text}`);
    const advice = /particles=(\d+) fills the dam break with ([\d,]+), which fit/.exec(card.text ?? '');
    expect(card.text).toMatch(/Too many particles for this GPU: [\d,]+ particles need \d+ MiB .* at most ([\d,]+) particles fit/);
    expect(advice).not.toBeNull();
    const fits = Number(/at most ([\d,]+) particles fit/.exec(card.text!)![1].replace(/,/g, ''));
    const filled = Number(advice![2].replace(/,/g, ''));
    expect(filled).toBeLessThanOrEqual(fits);
    expect(p.errors.splice(0).every((e) => e.includes('Too many particles'))).toBe(true);
    // The value it names starts, with the count it says.
    await p.goto(`/index.html?particles=${advice![1]}&paused=1`);
    const started = await p.run<{ particles: number }>(DEMO, 'ready', '#fluid', 0);
    expect(started.particles).toBe(filled);
  });
});
