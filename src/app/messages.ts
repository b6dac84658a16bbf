/**
 * Messages the user can act on, shown in the page and written to the console: errors (console.error),
 * warnings (console.warn), each with an optional action button (e.g. "Restart").
 */
export type Severity = 'error' | 'warning' | 'info';

export interface MessageAction {
  readonly label: string;
  readonly run: () => void;
}

export class MessageList {
  readonly element: HTMLElement;
  private readonly byKey = new Map<string, HTMLElement>();

  constructor(doc: Document) {
    this.element = doc.createElement('div');
    this.element.className = 'sph-messages';
    this.element.setAttribute('role', 'alert');
    this.element.setAttribute('aria-live', 'polite');
  }

  /** Shows a message; one with the same key replaces the previous one (e.g. the CFL warning). */
  show(text: string, options: { severity?: Severity; key?: string; action?: MessageAction; console?: boolean } = {}): void {
    const severity = options.severity ?? 'error';
    if (options.console !== false) {
      if (severity === 'error') console.error(text);
      else if (severity === 'warning') console.warn(text);
      else console.info(text);
    }
    if (options.key) this.clear(options.key);
    const doc = this.element.ownerDocument;
    const item = doc.createElement('div');
    item.className = `sph-message sph-${severity}`;
    item.dataset.severity = severity;
    const body = doc.createElement('span');
    body.textContent = text;
    item.append(body);
    if (options.action) {
      const button = doc.createElement('button');
      button.type = 'button';
      button.textContent = options.action.label;
      button.addEventListener('click', () => {
        item.remove();
        options.action!.run();
      });
      item.append(button);
    }
    const close = doc.createElement('button');
    close.type = 'button';
    close.className = 'sph-close';
    close.setAttribute('aria-label', 'dismiss');
    close.textContent = '×';
    close.addEventListener('click', () => item.remove());
    item.append(close);
    this.element.append(item);
    if (options.key) this.byKey.set(options.key, item);
  }

  clear(key: string): void {
    this.byKey.get(key)?.remove();
    this.byKey.delete(key);
  }

  /** The texts shown now (tests, the API). */
  get texts(): string[] {
    return [...this.element.querySelectorAll('.sph-message span')].map((s) => s.textContent ?? '');
  }

  /** The texts of the warnings and errors shown now (not the informational hints). */
  get problems(): string[] {
    return [...this.element.querySelectorAll('.sph-message:not(.sph-info) span')].map((s) => s.textContent ?? '');
  }
}
