/**
 * A card centred over the canvas, for states in which there is nothing to see yet or at all: the
 * pipelines compiling at start (with a spinner), or a start that failed (no WebGPU, too many
 * particles). Not dismissable: it goes when the state does.
 */
export class CenterCard {
  readonly element: HTMLElement;
  private readonly card: HTMLElement;

  constructor(doc: Document) {
    this.element = doc.createElement('div');
    this.element.className = 'sph-card-area';
    this.element.hidden = true;
    this.card = doc.createElement('div');
    this.card.className = 'sph-card';
    this.card.setAttribute('role', 'status');
    this.element.append(this.card);
  }

  /** `compact`: a smaller card at the bottom, over a poster that shows what cannot run. */
  show(options: { title?: string; text: string; busy?: boolean; compact?: boolean }): void {
    const doc = this.element.ownerDocument;
    const parts: HTMLElement[] = [];
    if (options.title) {
      const title = doc.createElement('h2');
      title.textContent = options.title;
      parts.push(title);
    }
    const body = doc.createElement('div');
    body.className = 'sph-card-text';
    if (options.busy) {
      const spinner = doc.createElement('span');
      spinner.className = 'sph-spinner';
      spinner.setAttribute('aria-hidden', 'true');
      body.append(spinner);
    }
    body.append(options.text);
    parts.push(body);
    this.card.replaceChildren(...parts);
    this.card.dataset.busy = String(options.busy ?? false);
    this.element.classList.toggle('sph-card-compact', options.compact ?? false);
    this.element.hidden = false;
  }

  /**
   * Shows a busy card with `text`, or where one is shown already changes only its text: a start's
   * progress changes many times a second, and a spinner made anew each time would never turn.
   */
  progress(text: string): void {
    const body = !this.element.hidden && this.card.dataset.busy === 'true' ? this.card.querySelector('.sph-card-text') : null;
    if (body?.lastChild?.nodeType === Node.TEXT_NODE) body.lastChild.textContent = text;
    else this.show({ text, busy: true });
  }

  hide(): void {
    this.element.hidden = true;
    this.card.replaceChildren();
  }

  /** The card's text while shown, else null (tests, the element). */
  get text(): string | null {
    return this.element.hidden ? null : (this.card.textContent ?? '');
  }
}

/** A short line in the middle of the canvas that fades out (e.g. how to zoom with the wheel). */
export class Hint {
  readonly element: HTMLElement;
  private timer: ReturnType<typeof setTimeout> | undefined;

  constructor(doc: Document) {
    this.element = doc.createElement('div');
    this.element.className = 'sph-hint';
    this.element.setAttribute('aria-live', 'polite');
  }

  show(text: string, ms = 2500): void {
    this.element.textContent = text;
    this.element.classList.add('sph-shown');
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.element.classList.remove('sph-shown'), ms);
  }

  /** The hint's text while it is shown, else null. */
  get text(): string | null {
    return this.element.classList.contains('sph-shown') ? this.element.textContent : null;
  }
}
