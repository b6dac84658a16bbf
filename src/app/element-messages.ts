import type { ParamKey, ParamValues } from '../params/schema.ts';
import type { ParamError } from '../params/validate.ts';
import { SCENES } from '../scenes/catalog.ts';
import { WEBGPU_BROWSERS, WebGpuUnavailableError } from '../gpu/device.ts';
import type { AppWarning, FrameStats } from './app-events.ts';
import { CenterCard, Hint } from './card.ts';
import { describeStartFailure, idleChangeNotes } from './launch.ts';
import { CapacityError } from '../sim/capacity.ts';
import { PosterView } from './poster.ts';
import { MessageList, type MessageAction } from './messages.ts';
import { slowDeviceSuggestion } from './slow-device.ts';
import { startProgressText, type StartProgress } from './start-progress.ts';

/**
 * What the <sph-fluid> element tells the user in words: the message list (warnings, errors and
 * notes, each also on the console), the card over the canvas (compiling, or why it could not
 * start) and the passing hint. It holds the rules of what is said when — a start's and a change's
 * rejected and idle values, a scene's own particle count, the app's warnings, the slow-device
 * offer — so that the element only says that something happened.
 */
export class ElementMessages {
  readonly list: MessageList;
  readonly card: CenterCard;
  readonly hint: Hint;
  readonly poster: PosterView;
  /** Step times [ms] measured at the current scene and count, for the slow-device offer (null once it was made). */
  private stepTimes: number[] | null = [];

  constructor(doc: Document) {
    this.list = new MessageList(doc);
    this.card = new CenterCard(doc);
    this.hint = new Hint(doc);
    this.poster = new PosterView(doc);
  }

  /** Texts of the messages shown now. */
  get texts(): string[] {
    return this.list.texts;
  }

  /** Texts of the warnings and errors shown now (hints such as the slow-device offer left out). */
  get problems(): string[] {
    return this.list.problems;
  }

  /** Rejected values, as warnings. */
  rejected(errors: readonly ParamError[]): void {
    for (const e of errors) this.list.show(e.message, { severity: 'warning' });
  }

  /** Notes on accepted values (e.g. one that does not act on the setup in force). */
  notes(notes: readonly string[]): void {
    for (const note of notes) this.list.show(note, { severity: 'info' });
  }

  /** The values a start resolved, with what was wrong or idle in them; `reducedMotion`: it starts paused because the system asks. */
  starting(errors: readonly ParamError[], notes: readonly string[], reducedMotion: boolean): void {
    this.rejected(errors);
    this.notes(notes);
    if (reducedMotion) this.list.show('Started paused because the system asks for reduced motion; press play to run.', { severity: 'info', console: false });
    this.poster.hide();
    this.card.show({ text: 'compiling shaders…', busy: true });
  }

  /** How far the start has got, on the card. */
  progress(p: StartProgress): void {
    this.card.progress(startProgressText(p));
  }

  started(): void {
    this.card.hide();
  }

  /**
   * Nothing can be drawn: the reason takes the canvas's place (and goes to the console). With a
   * poster, where the browser or the device cannot run the simulation at all, the poster does, under a shorter card: the reason's first sentence and what is shown
   * instead (the whole reason comes back if the poster cannot be loaded). Returns the reason.
   */
  startFailed(error: unknown, poster?: string | null, values?: Readonly<ParamValues>): string {
    const message = describeStartFailure(error, values);
    console.error(message);
    const title = error instanceof WebGpuUnavailableError ? 'WebGPU is not available' : 'The simulation could not start';
    const full = () => this.card.show({ title, text: message });
    // Too many particles is the user's to fix with a smaller count: the whole advice, no poster.
    if (!poster || error instanceof CapacityError) {
      full();
      return message;
    }
    this.poster.show(poster, 'the simulation as it runs where WebGPU is available', full);
    const shown = this.poster.shown?.video ? 'a recorded clip' : 'a picture';
    const browsers = error instanceof WebGpuUnavailableError && error.reason === 'no-webgpu' ? ` ${WEBGPU_BROWSERS}.` : '';
    this.card.show({ title, text: `${firstSentence(message)}${browsers} Shown instead: ${shown} of this setup.`, compact: true });
    return message;
  }

  /** What a change did besides the values given: rejected ones, idle ones, and a new scene's own particle count. */
  changed(changes: Partial<Record<ParamKey, unknown>>, errors: readonly ParamError[], before: Readonly<ParamValues>, after: Readonly<ParamValues>): void {
    // A new scene brings its own particle count: say so, rather than change it silently.
    if (after.scene !== before.scene && after.particles !== before.particles && !('particles' in changes)) {
      const n = (x: number) => x.toLocaleString('en');
      this.list.show(`${SCENES[after.scene].title} starts with its own particle count: ${n(after.particles)} (was ${n(before.particles)}). Set "particles" to change it.`, {
        severity: 'info',
        key: 'scene-count',
        console: false,
      });
    }
    this.rejected(errors);
    this.notes(idleChangeNotes(changes, errors, after));
  }

  /** The app deduplicates its warnings; a null message clears the one with that key. */
  warning(w: AppWarning): void {
    if (w.message === null) this.list.clear(w.key);
    else this.list.show(w.message, { severity: 'warning', key: w.key });
  }

  /** An error, with an optional way out (e.g. "Restart"). */
  error(message: string, action?: MessageAction): void {
    this.list.show(message, { action });
  }

  /**
   * On a device too slow for the count (the median step of a few frames over the budget), offers
   * once per scene and count a smaller count that fits, as a message with a one-click action (`use`).
   */
  offerFewerParticles(s: FrameStats, use: (particles: number) => void): void {
    if (this.stepTimes === null || s.stepMs === null) return;
    this.stepTimes.push(s.stepMs);
    const suggestion = slowDeviceSuggestion(s.particles, this.stepTimes);
    if (suggestion === undefined) return;
    this.stepTimes = null;
    if (suggestion === null) return;
    this.list.show(suggestion.message, {
      severity: 'info',
      key: 'slow-device',
      console: false,
      action: { label: `use ${suggestion.particles.toLocaleString('en')}`, run: () => use(suggestion.particles) },
    });
  }

  /** The fluid was refilled: the step times, and any offer made from them, were of the previous count. */
  refilled(): void {
    this.stepTimes = [];
    this.list.clear('slow-device');
  }

  /** The link to the current setup, copied to the clipboard or, where that failed, to copy by hand. */
  link(link: string, copied: boolean): void {
    this.list.show(copied ? `Link copied: ${link}` : `Copy this link: ${link}`, { severity: 'info', key: 'link', console: false });
  }
}

/** The first sentence of a message (up to its first '. '), for a card that must stay small. */
function firstSentence(text: string): string {
  const end = text.indexOf('. ');
  return end < 0 ? text : text.slice(0, end + 1);
}
