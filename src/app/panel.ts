import GUI, { type Controller, type NumberController } from 'lil-gui';
import { formatNumber } from '../params/format.ts';
import { PARAMS, PARAM_KEYS, type ParamGroup, type ParamKey, type ParamSpec, type ParamValues } from '../params/schema.ts';
import { PARTICLE_FILE_FORMATS, PARTICLE_FILE_LABELS } from './particle-files.ts';
import type { FileRequest } from './element-files.ts';
import { RECORD_LIMITS } from './video-recording.ts';

const GROUP_TITLES: Record<ParamGroup, string> = { scene: 'Scene', fluid: 'Fluid', time: 'Time stepping', render: 'Rendering', page: 'Page' };

export interface PanelActions {
  change(key: ParamKey, value: unknown): void;
  playPause(): void;
  step(): void;
  reset(): void;
  resetCamera(): void;
  copyLink(): void;
  /** Makes and downloads a file: the step's particles, a clip, the live validation's time series. */
  save(request: FileRequest): void;
  /** Arms the next click on the canvas to pick a particle to inspect. */
  pick(): void;
}

/**
 * The control panel (lil-gui), generated from the parameter schema: one controller per parameter,
 * sliders where the range is short, number fields otherwise (a value out of range is rejected with
 * a message naming the range, never clamped). Compact and collapsible.
 */
export class ControlPanel {
  private readonly gui: GUI;
  private readonly model: Record<string, unknown>;
  private readonly controllers = new Map<ParamKey, Controller>();
  private readonly playController: Controller;

  /** The folder of what can be taken out of the page: the particles, a clip, the time series. */
  private addFiles(actions: PanelActions): void {
    const files = this.gui.addFolder('save files and clips').close();
    for (const format of PARTICLE_FILE_FORMATS) files.add({ [format]: () => actions.save({ kind: 'particles', format }) }, format).name(`particles: ${PARTICLE_FILE_LABELS[format]}`);
    files.add({ series: () => actions.save({ kind: 'series' }) }, 'series').name('live validation: time series (CSV)');
    const clip = { seconds: 4, fps: 30, record: () => actions.save({ kind: 'clip', seconds: clip.seconds, fps: clip.fps }) };
    files.add(clip, 'seconds', RECORD_LIMITS.seconds.min, 60, 0.1).name('clip length [s, simulated]');
    files.add(clip, 'fps', [24, 30, 60]).name('clip frames per second');
    files.add(clip, 'record').name('record a clip (WebM, frame-exact)');
  }

  constructor(container: HTMLElement, values: ParamValues, actions: PanelActions) {
    this.gui = new GUI({ container, title: 'SPH fluid', injectStyles: false, width: 280 });
    this.model = { ...values, playPause: () => actions.playPause(), step: () => actions.step(), reset: () => actions.reset(), resetCamera: () => actions.resetCamera(), copyLink: () => actions.copyLink(), pick: () => actions.pick() };
    this.playController = this.gui.add(this.model, 'playPause').name(values.paused ? 'play (space)' : 'pause (space)');
    this.gui.add(this.model, 'step').name('step (→)');
    this.gui.add(this.model, 'reset').name('reset (R)');
    this.gui.add(this.model, 'resetCamera').name('reset camera');
    this.gui.add(this.model, 'copyLink').name('copy link to this setup');
    this.addFiles(actions);
    this.gui.add(this.model, 'pick').name('inspect a particle (Alt+click)');
    const folders = new Map<ParamGroup, GUI>();
    for (const key of PARAM_KEYS) {
      const spec: ParamSpec = PARAMS[key];
      let folder = folders.get(spec.group);
      if (!folder) folders.set(spec.group, (folder = this.gui.addFolder(GROUP_TITLES[spec.group])));
      let controller: Controller;
      if (spec.kind === 'enum') controller = folder.add(this.model, key, [...spec.options]);
      else if (spec.kind === 'boolean') controller = folder.add(this.model, key);
      else if (spec.step !== undefined && (spec.max - spec.min) / spec.step <= 2000) controller = folder.add(this.model, key, spec.min, spec.max, spec.step);
      else controller = folder.add(this.model, key);
      if (spec.kind === 'number') showFormatted(controller as NumberController);
      controller.name(spec.kind === 'number' && spec.unit ? `${spec.label} [${spec.unit}]` : spec.label);
      controller.domElement.title = spec.help;
      controller.domElement.dataset.param = key;
      controller.onFinishChange((value: unknown) => actions.change(key, value));
      this.controllers.set(key, controller);
    }
    folders.get('page')?.close();
    folders.get('render')?.close();
  }

  /** Shows current values (after a change from the URL, the API, a reset or a rejected input). */
  update(values: Readonly<ParamValues>, running: boolean): void {
    for (const key of PARAM_KEYS) {
      if (this.model[key] !== values[key]) {
        this.model[key] = values[key];
        this.controllers.get(key)?.updateDisplay();
      }
    }
    this.playController.name(running ? 'pause (space)' : 'play (space)');
  }

  /** Folds the panel to its title bar (a click on it opens it again). */
  collapse(): void {
    this.gui.close();
  }

  /** Hides the controllers of parameters that do not apply. */
  showOnly(applies: (key: ParamKey) => boolean): void {
    for (const [key, c] of this.controllers) c.show(applies(key));
  }

  destroy(): void {
    this.gui.destroy();
  }
}

/**
 * A number field shows its value as formatNumber does (1/30 as 0.0333, not 0.03333333333333333); lil-gui
 * only offers a fixed count of decimals. While the field is being edited it shows what is typed.
 */
function showFormatted(controller: NumberController): void {
  const plain = controller.updateDisplay.bind(controller);
  controller.updateDisplay = () => {
    plain();
    if (!controller._inputFocused) controller.$input.value = formatNumber(controller.getValue() as number);
    return controller;
  };
  controller.updateDisplay();
}
