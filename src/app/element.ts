import { PARAM_KEYS, type ParamKey, type ParamValues } from '../params/schema.ts';
import { parseParams, toQueryString, type ParamError } from '../params/validate.ts';
import { sceneDefaults } from '../scenes/setup.ts';
import type { FluidApp } from './fluid-app.ts';
import type { AppWarning, FrameStats } from './app-events.ts';
import { describeStartFailure, idleChangeNotes, launchApp, resolveValues } from './launch.ts';
import { MessageList } from './messages.ts';
import { ControlPanel } from './panel.ts';
import { paramApplies } from '../params/applicability.ts';
import { SCENES } from '../scenes/catalog.ts';
import { attachPointer } from './pointer.ts';
import { onDeviceLost } from './shared-gpu.ts';
import { StatsOverlay } from './stats-overlay.ts';
import { CenterCard, Hint } from './card.ts';
import { WebGpuUnavailableError } from '../gpu/device.ts';
import { slowDeviceSuggestion } from './slow-device.ts';
import { ColorLegend } from './color-legend.ts';
import { InspectorPanel } from './inspector-panel.ts';
import { PipelinePanel } from './pipeline-panel.ts';
import { PASS_GUIDE } from './pipeline-guide.ts';
import { neighbourCapacity } from '../sim/uniforms.ts';
import { ELEMENT_CSS, NARROW_WIDTH } from './styles.ts';

export const ELEMENT_NAME = 'sph-fluid';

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
 * instance scrolled off-screen stops drawing; `prefers-reduced-motion` starts it paused.
 */
export class SphFluidElement extends HTMLElement {
  static get observedAttributes(): string[] {
    return PARAM_KEYS;
  }

  /** Defaults of the embedding page, under the attributes: no control panel unless asked for (the demo page shows it). */
  pageDefaults: Partial<ParamValues> = { controls: false };
  /** Values from the page's URL, over the attributes; their errors are shown too. */
  urlValues: Partial<ParamValues> = {};
  urlErrors: ParamError[] = [];

  private app?: FluidApp;
  private starting?: Promise<void>;
  private readonly root: ShadowRoot;
  private readonly canvas: HTMLCanvasElement;
  private readonly messages: MessageList;
  private readonly stats: StatsOverlay;
  private readonly legend: ColorLegend;
  private readonly inspector: InspectorPanel;
  private readonly pipeline: PipelinePanel;
  /** The next click picks a particle to inspect (the panel's "pick a particle"). */
  private pickArmed = false;
  private readonly panelContainer: HTMLElement;
  private readonly card: CenterCard;
  private readonly hint: Hint;
  /** Step times [ms] measured at the current scene and count, for the slow-device hint (null once it was offered). */
  private stepTimes: number[] | null = [];
  private panel?: ControlPanel;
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
    this.messages = new MessageList(document);
    this.stats = new StatsOverlay(document);
    this.legend = new ColorLegend(document);
    this.pipeline = new PipelinePanel(document);
    this.inspector = new InspectorPanel(document, () => this.app?.scene.params.restDensity ?? 1000, () => void this.setParams({ inspect: -1 }));
    this.panelContainer = document.createElement('div');
    this.panelContainer.className = 'sph-panel';
    this.stats.element.hidden = true; // until the simulation runs
    this.card = new CenterCard(document);
    this.hint = new Hint(document);
    container.append(this.canvas, this.stats.element, this.legend.element, this.hint.element, this.card.element, this.panelContainer, this.pipeline.element, this.inspector.element, this.messages.element);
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
    return this.card.text;
  }

  /** The pipeline panel's text ('' outside the pipeline mode). */
  get pipelineText(): string {
    return this.pipeline.textContent;
  }

  /** The inspector panel's text ('' while nothing is inspected). */
  get inspectorText(): string {
    return this.inspector.text;
  }

  /** The hint shown over the canvas now (e.g. how to zoom), or null. */
  get hintText(): string | null {
    return this.hint.text;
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
    if (!this.app) return [{ key: '', message: 'the simulation is not running' }];
    const before = this.app.params;
    const errors = await this.app.setParams(changes);
    const after = this.app.params;
    // A new scene brings its own particle count: say so, rather than change it silently.
    if (after.scene !== before.scene && after.particles !== before.particles && !('particles' in changes)) {
      const n = (x: number) => x.toLocaleString('en');
      this.messages.show(`${SCENES[after.scene].title} starts with its own particle count: ${n(after.particles)} (was ${n(before.particles)}). Set "particles" to change it.`, {
        severity: 'info',
        key: 'scene-count',
        console: false,
      });
    }
    for (const e of errors) this.messages.show(e.message, { severity: 'warning' });
    for (const note of idleChangeNotes(changes, errors, after)) this.messages.show(note, { severity: 'info' });
    this.syncPanel();
    return errors;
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
    void this.setParams({ [key]: value ?? sceneDefaults(this.app.params.scene)[key] });
  }

  private resetReady(): void {
    this.ready = new Promise((resolve) => (this.resolveReady = resolve));
  }

  private attributeValues(): { values: Partial<Record<ParamKey, unknown>>; errors: ParamError[] } {
    const entries: [string, string][] = [];
    for (const attribute of [...this.attributes]) if (attribute.name !== 'tabindex' && attribute.name !== 'style' && attribute.name !== 'class' && attribute.name !== 'id') entries.push([attribute.name, attribute.value]);
    return parseParams(entries);
  }

  private async start(): Promise<void> {
    const attributes = this.attributeValues();
    const reducedMotion = typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
    const motion: Partial<ParamValues> = reducedMotion ? { paused: true } : {};
    const { values, errors, notes } = resolveValues([this.pageDefaults, motion, attributes.values, this.urlValues]);
    for (const e of [...attributes.errors, ...this.urlErrors, ...errors]) this.messages.show(e.message, { severity: 'warning' });
    for (const note of notes) this.messages.show(note, { severity: 'info' });
    if (reducedMotion && values.paused) this.messages.show('Started paused because the system asks for reduced motion; press play to run.', { severity: 'info', console: false });
    this.card.show({ text: 'compiling shaders…', busy: true });
    try {
      this.app = await launchApp(this.canvas, values);
      this.card.hide();
    } catch (error) {
      const message = describeStartFailure(error);
      // Nothing can be drawn: the reason takes the canvas's place (and goes to the console).
      console.error(message);
      this.card.show({ title: error instanceof WebGpuUnavailableError ? 'WebGPU is not available' : 'The simulation could not start', text: message });
      this.dispatch('sph-error', { message });
      this.starting = undefined;
      this.resolveReady();
      return;
    }
    if (!this.isConnected) {
      this.stop();
      return;
    }
    this.wire(this.app);
    this.resolveReady();
    this.dispatch('sph-ready', { particles: this.app.simulation.particleCount });
  }

  private wire(app: FluidApp): void {
    this.stats.element.hidden = !app.params.stats;
    this.panelContainer.hidden = !app.params.controls;
    this.panel = new ControlPanel(this.panelContainer, app.params, {
      change: (key, value) => void this.setParams({ [key]: value }),
      playPause: () => (app.isRunning ? this.pause() : this.play()),
      step: () => this.step(),
      reset: () => void this.reset(),
      resetCamera: () => app.resetCamera(),
      copyLink: () => void this.copyLink(),
      pick: () => {
        this.pickArmed = true;
        this.hint.show('click a particle to inspect it (or Alt+click at any time)');
      },
    });
    this.inspector.update(app.simulation.inspected, null);
    this.showPipeline(app);
    this.updateLegend(app);
    this.cleanups.push(
      app.events.on('stats', (s) => {
        this.stats.update(s);
        this.pipeline.noteTimes(s.passes);
        this.offerFewerParticles(s);
        this.dispatch('sph-stats', s);
      }),
      app.events.on('reset', () => {
        this.stats.reset();
        this.stepTimes = [];
        this.messages.clear('slow-device'); // measured at the previous count
      }),
      app.events.on('warning', (w) => this.showWarning(w)),
      app.events.on('inspection', (i) => this.inspector.update(app.simulation.inspected, i)),
      app.events.on('pass', (p) => {
        this.pipeline.passRan(p.label, p.index, p.labels);
        if (PASS_GUIDE[p.label]?.offsets)
          app.simulation
            .readGrid()
            .then((grid) => this.pipeline.showOffsets(grid))
            .catch(() => undefined); // a rebuilt simulation: the next pass shows them again
      }),
      app.events.on('render', () => this.updateLegend(app)),
      app.events.on('change', (c) => {
        if (c.keys.includes('inspect') || c.keys.includes('scene') || c.keys.includes('particles')) this.inspector.update(app.simulation.inspected, null);
        this.showPipeline(app);
        this.stats.element.hidden = !c.values.stats;
        this.panelContainer.hidden = !c.values.controls;
        this.updateLegend(app);
        this.syncPanel();
        this.dispatch('sph-change', c);
      }),
      app.events.on('error', (e) => {
        this.messages.show(e.message);
        this.dispatch('sph-error', { message: e.message });
      }),
      attachPointer(this.canvas, app, {
        hint: (text) => this.hint.show(text),
        focused: () => document.activeElement === this,
        takePick: () => {
          const armed = this.pickArmed;
          this.pickArmed = false;
          return armed;
        },
        picked: (id) => {
          if (id === null) this.hint.show('no particle there: click on the water');
          this.syncPanel();
        },
      }),
      onDeviceLost((message) => {
        const values = this.app?.params;
        // Stop drawing into a dead device; the values are kept for the restart.
        this.stop();
        if (values) this.urlValues = { ...values };
        this.messages.show(message, { action: { label: 'Restart', run: () => void this.restart() } });
        this.dispatch('sph-error', { message });
      }),
      this.keyboard(),
    );
    // On a narrow element (a phone) the open panel would hide most of the fluid.
    if (this.clientWidth > 0 && this.clientWidth < NARROW_WIDTH) this.panel.collapse();
    for (const w of app.warnings) this.showWarning(w);
    this.syncPanel();
    if (typeof IntersectionObserver === 'function') {
      const observer = new IntersectionObserver((entries) => app.setVisible(entries.some((e) => e.isIntersecting)));
      observer.observe(this);
      this.cleanups.push(() => observer.disconnect());
    }
  }

  /**
   * On a device too slow for the count (the median step of a few frames over the budget), offers
   * once per scene and count a smaller count that fits, as a message with a one-click action.
   */
  /** The pipeline panel, in the pipeline mode. */
  private showPipeline(app: FluidApp): void {
    const labels = app.simulation.passLabels.filter((l) => l !== 'inspect');
    if (!app.params.pipeline) this.pipeline.reset();
    this.pipeline.show(app.params.pipeline, labels, app.simulation.passesDone);
  }

  /** The legend of the colour mode, with what the pipeline modes label: the voxel edge, the count, the lists' capacity. */
  private updateLegend(app: FluidApp): void {
    const sim = app.simulation;
    this.legend.update(app.renderer.current, { voxelSize: sim.gridSpec.cellSize, particleCount: sim.particleCount, listCapacity: neighbourCapacity(sim.state.neighbourStride) });
  }

  private offerFewerParticles(s: FrameStats): void {
    if (this.stepTimes === null || s.stepMs === null) return;
    this.stepTimes.push(s.stepMs);
    const suggestion = slowDeviceSuggestion(s.particles, this.stepTimes);
    if (suggestion === undefined) return;
    this.stepTimes = null;
    if (suggestion === null) return;
    this.messages.show(suggestion.message, {
      severity: 'info',
      key: 'slow-device',
      console: false,
      action: { label: `use ${suggestion.particles.toLocaleString('en')}`, run: () => void this.setParams({ particles: suggestion.particles }) },
    });
  }

  /** The app deduplicates its warnings; a null message clears the one with that key. */
  private showWarning(w: AppWarning): void {
    if (w.message === null) this.messages.clear(w.key);
    else this.messages.show(w.message, { severity: 'warning', key: w.key });
    this.dispatch('sph-warning', w);
  }

  /** Space: play/pause, →: one step, R: reset (when the element has focus). */
  private keyboard(): () => void {
    const listener = (event: KeyboardEvent) => {
      if (event.target !== this || event.ctrlKey || event.metaKey || event.altKey) return;
      if (event.key === ' ') {
        event.preventDefault();
        if (this.app?.isRunning) this.pause();
        else this.play();
      } else if (event.key === 'ArrowRight') {
        event.preventDefault();
        this.pause();
        this.step();
      } else if (event.key === 'r' || event.key === 'R') void this.reset();
    };
    this.addEventListener('keydown', listener);
    return () => this.removeEventListener('keydown', listener);
  }

  private async copyLink(): Promise<void> {
    const link = this.link();
    try {
      await navigator.clipboard.writeText(link);
      this.messages.show(`Link copied: ${link}`, { severity: 'info', key: 'link', console: false });
    } catch {
      this.messages.show(`Copy this link: ${link}`, { severity: 'info', key: 'link', console: false });
    }
  }

  private async restart(): Promise<void> {
    const values = this.app?.params;
    this.stop();
    if (values) this.urlValues = { ...values };
    this.urlErrors = [];
    this.resetReady();
    this.starting = this.start();
    await this.starting;
  }

  private stop(): void {
    for (const cleanup of this.cleanups.splice(0)) cleanup();
    this.panel?.destroy();
    this.panel = undefined;
    this.app?.destroy();
    this.app = undefined;
    this.starting = undefined;
  }

  private syncPanel(): void {
    if (!this.app || !this.panel) return;
    const values = this.app.params;
    this.panel.update(values, this.app.isRunning);
    this.panel.showOnly((key) => paramApplies(key, values, SCENES[values.scene]));
  }

  private dispatch<K extends keyof SphFluidEventMap>(type: K, detail: SphFluidEventMap[K]): void {
    this.dispatchEvent(new CustomEvent(type, { detail, bubbles: true, composed: true }));
  }
}

export function defineSphFluid(name = ELEMENT_NAME): void {
  if (!customElements.get(name)) customElements.define(name, SphFluidElement);
}
