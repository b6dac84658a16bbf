import { PARAM_KEYS, type ParamKey, type ParamValues } from '../params/schema.ts';
import { parseParams, toQueryString, type ParamError } from '../params/validate.ts';
import { sceneDefaults } from '../scenes/setup.ts';
import type { FluidApp } from './fluid-app.ts';
import type { AppWarning, FrameStats } from './app-events.ts';
import { launchApp, resolveValues } from './launch.ts';
import { ElementControls } from './element-controls.ts';
import { ElementMessages } from './element-messages.ts';
import { ElementReadouts } from './element-readouts.ts';
import { attachPointer } from './pointer.ts';
import { onDeviceLost } from './shared-gpu.ts';
import { ELEMENT_CSS } from './styles.ts';
import { exportParticles } from './particle-export.ts';
import type { ParticleFileFormat } from './particle-files.ts';
import { saveRequested } from './element-files.ts';
import { ElementFit } from './element-fit.ts';
import type { RecordOptions } from './video-recording.ts';

export const ELEMENT_NAME = 'sph-fluid';

/** The attributes that are no parameters: HTML's own, and `poster` (shown where it cannot run: src/app/poster.ts). */
const PAGE_ATTRIBUTES = new Set(['tabindex', 'style', 'class', 'id', 'poster']);

/** Events the element dispatches (CustomEvent detail types). */
export interface SphFluidEventMap {
  'sph-ready': { particles: number };
  'sph-stats': FrameStats;
  'sph-change': { values: ParamValues; keys: ParamKey[] };
  'sph-error': { message: string };
  'sph-warning': AppWarning;
}

/**
 * `<sph-fluid scene="dam-break" particles="16384" controls>`: a simulation in a page. Attributes
 * mirror the URL parameters (same names, same checks); several instances share one GPU device; an
 * instance scrolled off-screen stops drawing; `prefers-reduced-motion` starts it paused. The
 * element holds the lifecycle and the public API; what it says is src/app/element-messages.ts,
 * what it shows of the app src/app/element-readouts.ts, its panel and keys
 * src/app/element-controls.ts.
 */
export class SphFluidElement extends HTMLElement {
  static get observedAttributes(): string[] {
    return PARAM_KEYS;
  }

  /** The page's poster where the element names none (src/app/poster.ts): shown if the simulation cannot start. */
  pagePoster: string | null = null;

  /** Defaults of the embedding page, under the attributes: no control panel unless asked for (the demo page shows it). */
  pageDefaults: Partial<ParamValues> = { controls: false };
  /** Values from the page's URL, over the attributes; their errors are shown too. */
  urlValues: Partial<ParamValues> = {};
  urlErrors: ParamError[] = [];
  /** What the URL's parsing noted (a parameter given twice). */
  urlNotes: string[] = [];
  /** The values of the run a Restart replaces: they start the next one, and are no user's to note. */
  private keptValues: Partial<ParamValues> = {};
  /** The Restart in progress, if any: a second click joins it. */
  private restarting?: Promise<void>;

  private app?: FluidApp;
  private starting?: Promise<void>;
  private readonly root: ShadowRoot;
  private readonly canvas: HTMLCanvasElement;
  private readonly messages: ElementMessages;
  private readonly readouts: ElementReadouts;
  private readonly controls: ElementControls;
  /** The default particle count fitted to the device while the user has not set one (src/app/element-fit.ts). */
  private readonly fit: ElementFit;
  private cleanups: (() => void)[] = [];
  private ready!: Promise<void>;
  private resolveReady!: () => void;

  constructor() {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = ELEMENT_CSS;
    const container = document.createElement('div');
    container.className = 'sph-root';
    this.canvas = document.createElement('canvas');
    this.messages = new ElementMessages(document);
    this.readouts = new ElementReadouts(document, () => this.app?.scene.params.restDensity ?? 1000, () => quietly(this.setParams({ inspect: -1 })));
    this.controls = new ElementControls(document);
    this.fit = new ElementFit(this.messages);
    const { stats, legend, pipeline, inspector } = this.readouts;
    const { hint, card, list, poster } = this.messages;
    container.append(this.canvas, poster.element, stats.element, legend.element, hint.element, card.element, this.controls.container, pipeline.element, inspector.element, list.element);
    this.root.append(style, container);
    this.resetReady();
  }

  /** Resolves once the simulation runs (or has failed to start, with the reason shown). */
  get whenReady(): Promise<void> {
    return this.ready;
  }

  get params(): Readonly<ParamValues> | undefined {
    return this.app?.params;
  }

  get fluid(): FluidApp | undefined {
    return this.app;
  }

  /** Texts of the messages shown now. */
  get messageTexts(): string[] {
    return this.messages.texts;
  }

  /** Texts of the warnings and errors shown now (hints such as the slow-device offer left out). */
  get problemTexts(): string[] {
    return this.messages.problems;
  }

  /** The text of the card over the canvas (compiling, or why it could not start), or null. */
  get cardText(): string | null {
    return this.messages.card.text;
  }

  /** The pipeline panel's text ('' outside the pipeline mode). */
  get pipelineText(): string {
    return this.readouts.pipeline.textContent;
  }

  /** The inspector panel's text ('' while nothing is inspected). */
  get inspectorText(): string {
    return this.readouts.inspector.text;
  }

  /** The hint shown over the canvas now (e.g. how to zoom), or null. */
  get hintText(): string | null {
    return this.messages.hint.text;
  }

  play(): void {
    this.app?.play();
    this.syncPanel();
  }
  pause(): void {
    this.app?.pause();
    this.syncPanel();
  }
  /** Advances `count` steps, or in the pipeline mode `count` passes. */
  step(count = 1): void {
    if (!this.app?.params.pipeline) {
      this.app?.step(count);
      return;
    }
    for (let k = 0; k < count; k++) this.app.stepPass();
    this.syncPanel();
  }
  reset(): Promise<void> {
    return this.app ? this.app.reset() : Promise.resolve();
  }

  /** Applies values; each invalid one is rejected with a message naming it and its range. */
  async setParams(changes: Partial<Record<ParamKey, unknown>>): Promise<ParamError[]> {
    const app = this.app;
    if (!app) return [{ key: '', message: 'the simulation is not running' }];
    if ('particles' in changes) this.fit.stop();
    const before = app.params;
    const errors = await app.setParams(changes);
    // The app may have gone meanwhile (a lost device stops it): then its loss is what is shown.
    if (this.app !== app) return errors;
    this.messages.changed(changes, errors, before, app.params);
    this.syncPanel();
    return errors;
  }

  /** The particles of the current step as a file (PLY, CSV or VTK PolyData; src/app/particle-files.ts). */
  export(format: ParticleFileFormat): Promise<Blob> {
    if (!this.app) return Promise.reject(new Error('export: the simulation is not running'));
    return exportParticles(this.app.simulation, this.app.params, format);
  }

  /** A frame-exact WebM of `seconds` simulated seconds from now at `fps` (src/app/video-recording.ts). */
  record(options: RecordOptions): Promise<Blob> {
    if (!this.app) return Promise.reject(new Error('record: the simulation is not running'));
    return this.app.record(options);
  }

  /** The live validation's readings since the last reset as CSV ('' before the first; src/app/live-series.ts). */
  seriesCsv(): string {
    return this.app?.series.csv() ?? '';
  }

  /** A link that reproduces the current setup. */
  link(base = location.href): string {
    if (!this.app) return base;
    const url = new URL(base);
    url.search = toQueryString(this.app.params, sceneDefaults(this.app.params.scene));
    return url.href;
  }

  connectedCallback(): void {
    // Focusable, for the keyboard shortcuts (set here: a constructor may not add attributes).
    if (!this.hasAttribute('tabindex')) this.tabIndex = 0;
    this.starting ??= this.start();
  }

  disconnectedCallback(): void {
    this.stop();
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    if (!this.app) return;
    const key = name as ParamKey;
    quietly(this.setParams({ [key]: value ?? sceneDefaults(this.app.params.scene)[key] }));
  }

  private resetReady(): void {
    this.ready = new Promise((resolve) => (this.resolveReady = resolve));
  }

  private attributeValues(): { values: Partial<Record<ParamKey, unknown>>; errors: ParamError[] } {
    const entries: [string, string][] = [];
    for (const attribute of [...this.attributes]) if (!PAGE_ATTRIBUTES.has(attribute.name)) entries.push([attribute.name, attribute.value]);
    return parseParams(entries);
  }

  private async start(): Promise<void> {
    const attributes = this.attributeValues();
    const reducedMotion = typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
    const motion: Partial<ParamValues> = reducedMotion ? { paused: true } : {};
    const { values, errors, notes } = resolveValues([this.pageDefaults, motion, attributes.values, this.urlValues], this.keptValues);
    this.messages.starting([...attributes.errors, ...this.urlErrors, ...errors], [...this.urlNotes, ...notes], reducedMotion && values.paused);
    // A loss while starting (the adapter or device request, compiling, the first frames) comes
    // before the app exists to be told: it is caught here and handled once the start settles.
    let lostWhileStarting: string | undefined;
    const stopWatching = onDeviceLost((message) => (lostWhileStarting ??= message));
    try {
      this.app = await launchApp(this.canvas, values, (p) => this.messages.progress(p));
      this.messages.started();
    } catch (error) {
      stopWatching();
      if (lostWhileStarting !== undefined) this.deviceLost(lostWhileStarting, values);
      else this.dispatch('sph-error', { message: this.messages.startFailed(error, this.getAttribute('poster') ?? this.pagePoster, values) });
      this.starting = undefined;
      this.resolveReady();
      return;
    }
    stopWatching();
    if (!this.isConnected) {
      this.stop();
      return;
    }
    if (lostWhileStarting !== undefined) {
      this.deviceLost(lostWhileStarting);
      this.resolveReady();
      return;
    }
    this.wire(this.app, [this.pageDefaults, attributes.values, this.urlValues, this.keptValues].some((layer) => 'particles' in layer));
    this.resolveReady();
    this.dispatch('sph-ready', { particles: this.app.simulation.particleCount });
  }

  /** Connects the readouts, the controls, the pointer and the messages to `app`. */
  private wire(app: FluidApp, given: boolean): void {
    const hint = (text: string) => this.messages.hint.show(text);
    this.cleanups.push(
      // The readouts first: the element's own listeners below dispatch, and a page's handler then sees them current.
      ...this.readouts.attach(app),
      this.controls.attach(this, app, {
        change: (key, value) => quietly(this.setParams({ [key]: value })),
        togglePlay: () => this.togglePlay(),
        pause: () => this.pause(),
        step: () => this.step(),
        reset: () => quietly(this.reset()),
        copyLink: () => void this.copyLink(),
        save: (request) => void saveRequested(app, request, this.messages),
        hint,
      }),
      this.fit.attach(
        app,
        given,
        (particles) => quietly(app.setParams({ particles }).then(() => this.syncPanel())),
        (particles) => quietly(this.setParams({ particles })),
        (text) => (this.readouts.stats.countNote = text),
      ),
      app.events.on('stats', (s) => {
        // While the default count is fitted to the device, the fit answers a slow device.
        if (!this.fit.active) this.messages.offerFewerParticles(s, (particles) => quietly(this.setParams({ particles })));
        this.dispatch('sph-stats', s);
      }),
      app.events.on('reset', () => this.messages.refilled()),
      app.events.on('warning', (w) => this.showWarning(w)),
      app.events.on('change', (c) => {
        this.syncPanel();
        this.dispatch('sph-change', c);
      }),
      app.events.on('error', (e) => {
        this.messages.error(e.message);
        this.dispatch('sph-error', { message: e.message });
      }),
      attachPointer(this.canvas, app, {
        hint,
        focused: () => document.activeElement === this,
        takePick: () => this.controls.takePick(),
        picked: (id) => {
          if (id === null) hint('no particle there: click on the water');
          this.syncPanel();
        },
      }),
      onDeviceLost((message) => this.deviceLost(message)),
    );
    for (const w of app.warnings) this.showWarning(w);
    this.syncPanel();
    if (typeof IntersectionObserver === 'function') {
      const observer = new IntersectionObserver((entries) => app.setVisible(entries.some((e) => e.isIntersecting)));
      observer.observe(this);
      this.cleanups.push(() => observer.disconnect());
    }
  }

  private togglePlay(): void {
    if (this.app?.isRunning) this.pause();
    else this.play();
  }

  private showWarning(w: AppWarning): void {
    this.messages.warning(w);
    this.dispatch('sph-warning', w);
  }

  private async copyLink(): Promise<void> {
    const link = this.link();
    try {
      await navigator.clipboard.writeText(link);
      this.messages.link(link, true);
    } catch {
      this.messages.link(link, false);
    }
  }

  /**
   * The device is gone: stop drawing into it and offer a Restart with the values of this run
   * (`values`: those a start was begun with, where the loss came before its app).
   */
  private deviceLost(message: string, values?: ParamValues): void {
    this.stopKeepingValues(values);
    this.messages.error(message, { label: 'Restart', run: () => void this.restart() });
    this.dispatch('sph-error', { message });
  }

  /** Starts again on a new device; while one Restart is in progress, another call joins it. */
  private restart(): Promise<void> {
    this.restarting ??= (async () => {
      this.stopKeepingValues();
      this.urlErrors = [];
      this.urlNotes = [];
      this.resetReady();
      this.starting = this.start();
      await this.starting;
    })().finally(() => (this.restarting = undefined));
    return this.restarting;
  }

  /** Stops, keeping the current values (or `values`) for the next start. */
  private stopKeepingValues(values: ParamValues | undefined = this.app?.params): void {
    this.stop();
    if (values) this.keptValues = { ...values };
  }

  private stop(): void {
    for (const cleanup of this.cleanups.splice(0)) cleanup();
    this.app?.destroy();
    this.app = undefined;
    this.starting = undefined;
  }

  private syncPanel(): void {
    if (this.app) this.controls.sync(this.app);
  }

  private dispatch<K extends keyof SphFluidEventMap>(type: K, detail: SphFluidEventMap[K]): void {
    this.dispatchEvent(new CustomEvent(type, { detail, bubbles: true, composed: true }));
  }
}

declare global {
  // document.querySelector('sph-fluid'), createElement('sph-fluid') and the like are typed as the element.
  interface HTMLElementTagNameMap {
    'sph-fluid': SphFluidElement;
  }
}

/**
 * For a promise of the app's that no one waits for (a control's change, a reset): its failure is
 * told already (the app's 'error' event shows it on the element) and must not surface again as an
 * uncaught rejection.
 */
function quietly(promise: Promise<unknown>): void {
  promise.catch(() => undefined);
}

export function defineSphFluid(name = ELEMENT_NAME): void {
  if (!customElements.get(name)) customElements.define(name, SphFluidElement);
}
