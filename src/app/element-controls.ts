import type { ParamKey } from '../params/schema.ts';
import { paramApplies } from '../params/applicability.ts';
import { SCENES } from '../scenes/catalog.ts';
import type { FluidApp } from './fluid-app.ts';
import type { FileRequest } from './element-files.ts';
import { ControlPanel } from './panel.ts';
import { NARROW_WIDTH } from './styles.ts';

/** What the element's controls ask of it. */
export interface ElementActions {
  change(key: ParamKey, value: unknown): void;
  togglePlay(): void;
  pause(): void;
  step(): void;
  reset(): void;
  copyLink(): void;
  /** Makes and downloads a file (the step's particles, a clip, the time series). */
  save(request: FileRequest): void;
  /** Says, briefly over the canvas, what the next click will do. */
  hint(text: string): void;
}

/**
 * The <sph-fluid> element's controls: the lil-gui panel (src/app/panel.ts) in its container, the
 * keyboard shortcuts, and the panel's "inspect a particle", which arms the next click (the pointer
 * takes it: src/app/pointer.ts). The buttons and the keys call the same actions, so a shortcut does
 * exactly what its button does.
 */
export class ElementControls {
  readonly container: HTMLElement;
  private panel?: ControlPanel;
  /** The next click picks a particle to inspect (the panel's "pick a particle"). */
  private pickArmed = false;

  constructor(doc: Document) {
    this.container = doc.createElement('div');
    this.container.className = 'sph-panel';
  }

  /** Builds the panel for `app` and listens to `host`'s keys; returns the function that takes both away. */
  attach(host: HTMLElement, app: FluidApp, actions: ElementActions): () => void {
    this.showIfAsked(app);
    const panel = new ControlPanel(this.container, app.params, {
      change: (key, value) => actions.change(key, value),
      playPause: () => actions.togglePlay(),
      step: () => actions.step(),
      reset: () => actions.reset(),
      resetCamera: () => app.resetCamera(),
      copyLink: () => actions.copyLink(),
      save: (request) => actions.save(request),
      pick: () => {
        this.pickArmed = true;
        actions.hint('click a particle to inspect it (or Alt+click at any time)');
      },
    });
    this.panel = panel;
    // On a narrow element (a phone) the open panel would hide most of the fluid.
    if (host.clientWidth > 0 && host.clientWidth < NARROW_WIDTH) panel.collapse();
    const unlisten = listenToKeys(host, actions);
    return () => {
      unlisten();
      panel.destroy();
      if (this.panel === panel) this.panel = undefined;
    };
  }

  /** Whether this click picks a particle (asked, and disarmed, on each press). */
  takePick(): boolean {
    const armed = this.pickArmed;
    this.pickArmed = false;
    return armed;
  }

  /** Shows `app`'s values and state, and only the parameters that apply to them. */
  sync(app: FluidApp): void {
    if (!this.panel) return;
    const values = app.params;
    this.showIfAsked(app);
    this.panel.update(values, app.isRunning);
    this.panel.showOnly((key) => paramApplies(key, values, SCENES[values.scene]));
  }

  private showIfAsked(app: FluidApp): void {
    this.container.hidden = !app.params.controls;
  }
}

/** Space: play/pause, →: pause and one step, R: reset (when `host` itself has the focus). Returns the function that stops listening. */
function listenToKeys(host: HTMLElement, actions: ElementActions): () => void {
  const listener = (event: KeyboardEvent) => {
    if (event.target !== host || event.ctrlKey || event.metaKey || event.altKey) return;
    if (event.key === ' ') {
      event.preventDefault();
      actions.togglePlay();
    } else if (event.key === 'ArrowRight') {
      event.preventDefault();
      actions.pause();
      actions.step();
    } else if (event.key === 'r' || event.key === 'R') actions.reset();
  };
  host.addEventListener('keydown', listener);
  return () => host.removeEventListener('keydown', listener);
}
