import type { AppWarning } from './app-events.ts';

/**
 * The warnings in force, one per key. A condition is checked every frame, but the page must hear
 * of it only when it starts, changes wording or ends: the board passes a warning on only then, and
 * keeps the current ones for a listener that attaches late.
 */
export class WarningBoard {
  private readonly active = new Map<AppWarning['key'], string>();

  constructor(private readonly changed: (warning: AppWarning) => void) {}

  /** Puts a warning up (message null takes it down). */
  set(warning: AppWarning): void {
    if (warning.message === null) {
      if (!this.active.delete(warning.key)) return;
    } else {
      if (this.active.get(warning.key) === warning.message) return;
      this.active.set(warning.key, warning.message);
    }
    this.changed(warning);
  }

  get current(): AppWarning[] {
    return [...this.active].map(([key, message]) => ({ key, message }));
  }
}
