import { SCENES } from '../scenes/catalog.ts';
import { sceneDefaults } from '../scenes/setup.ts';
import { DeviceFit, FIT_FPS, flowTimeStep, predictedFrameMs } from './device-fit.ts';
import type { ElementMessages } from './element-messages.ts';
import type { FluidApp } from './fluid-app.ts';

/**
 * The element's side of the default count's fit (src/app/device-fit.ts): it feeds the frames'
 * GPU timings to the fit while the user has not set `particles`, applies its decision as a default
 * (not as the user's value), and says so with a way back to the scene's own default. Setting
 * `particles` ends it; a new scene starts it again.
 */
export class ElementFit {
  private fit = new DeviceFit();
  /** Says in the stats overlay, beside the count, whether it is the fitted one. */
  private note: (text: string | null) => void = () => undefined;

  constructor(private readonly messages: ElementMessages) {}

  /** Whether the count is still being fitted (no slow-device offer meanwhile: the fit answers that). */
  get active(): boolean {
    return this.fit.active;
  }

  /** The user set `particles`: the count is theirs from now on. */
  stop(): void {
    this.fit.stop();
    this.note(null);
  }

  /**
   * Listens to `app`'s frames; `given`: the user gave `particles` (then nothing is fitted).
   * `apply` sets a count as a default; `choose` sets it as the user's; `note` says beside the count
   * in the stats overlay that it was fitted. Returns the unlisten function.
   */
  attach(app: FluidApp, given: boolean, apply: (particles: number) => void, choose: (particles: number) => void, note: (text: string | null) => void): () => void {
    this.note = note;
    if (given) this.fit.stop();
    const offStats = app.events.on('stats', (s) => {
      if (!this.fit.active || s.stepMs === null || s.renderMs === null || s.stepsPerFrame === 0) return;
      const params = app.scene.params;
      const sample = { particles: app.params.particles, stepMs: s.stepMs, renderMs: s.renderMs, dt: Math.min(s.dt, flowTimeStep(params)) };
      const decision = this.fit.add(sample);
      if (decision === undefined || decision === 'keep') return;
      const scene = SCENES[app.params.scene];
      const own = sceneDefaults(app.params.scene).particles;
      const n = (x: number) => x.toLocaleString('en');
      // A frame that keeps real time covers 1/FIT_FPS s; its predicted GPU time says how fast this GPU runs that, back to back.
      const speed = (count: number) => 1000 / FIT_FPS / predictedFrameMs(sample, count);
      const percent = (count: number) => `${(100 * speed(count)).toPrecision(2)} % of real time`;
      apply(decision.particles);
      note('fitted to this GPU');
      const chosen = speed(decision.particles) >= 1 ? `the most that keep real time at ${FIT_FPS} fps on this GPU` : `the fewest offered: on this GPU they run at about ${percent(decision.particles)}`;
      this.messages.list.show(
        `Particles: ${n(decision.particles)}, ${chosen} (${sample.particles === own ? 'measured' : 'predicted'}: ` +
          `the ${scene.title.toLowerCase()}'s default of ${n(own)} would run at ${speed(own) >= 1 ? 'real time' : `about ${percent(own)}`}). Set "particles" to choose.`,
        { severity: 'info', key: 'fit', console: true, action: decision.particles !== own ? { label: `use ${n(own)}`, run: () => choose(own) } : undefined },
      );
    });
    const offReset = app.events.on('reset', () => this.fit.restart());
    const offChange = app.events.on('change', (c) => {
      // A new scene brings its own default count, fitted anew unless the user set one.
      if (c.keys.includes('scene') && !c.keys.includes('particles')) {
        this.fit = new DeviceFit();
        note(null);
      }
      else this.fit.restart();
    });
    return () => {
      offStats();
      offReset();
      offChange();
    };
  }
}
