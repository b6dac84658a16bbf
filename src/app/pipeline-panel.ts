import { PASS_GUIDE } from './pipeline-guide.ts';
import type { GridReadback } from '../sim/probe.ts';

/**
 * The pipeline mode's panel: the step's passes with the one just run marked, what it does (the
 * slides' stage and formula, src/app/pipeline-guide.ts), its GPU time where the stats measure it,
 * and after the sort's offsets are known, how the particles fill the voxels.
 */
export class PipelinePanel {
  readonly element: HTMLElement;
  private readonly list: HTMLElement;
  private readonly stage: HTMLElement;
  private readonly text: HTMLElement;
  private readonly extra: HTMLElement;
  private readonly times = new Map<string, number>();
  private current: string | null = null;

  constructor(doc: Document) {
    this.element = doc.createElement('div');
    this.element.className = 'sph-pipeline';
    this.element.hidden = true;
    this.list = doc.createElement('div');
    this.list.className = 'sph-pipeline-list';
    this.stage = doc.createElement('div');
    this.stage.className = 'sph-pipeline-stage';
    this.text = doc.createElement('div');
    this.extra = doc.createElement('div');
    this.extra.className = 'sph-pipeline-extra';
    this.element.append(this.list, this.stage, this.text, this.extra);
  }

  /** The panel's text (tests read it). */
  get textContent(): string {
    return this.element.hidden ? '' : (this.element.textContent ?? '');
  }

  show(visible: boolean, labels: readonly string[], next: number): void {
    this.element.hidden = !visible;
    if (!visible) return;
    if (this.current === null) {
      this.renderList(labels, -1);
      this.stage.textContent = `press → to run the step's first pass, ${labels[next] ?? labels[0]}`;
      this.text.textContent = 'Each press runs one pass of the step on the GPU and shows what it wrote.';
      this.extra.textContent = '';
    }
  }

  /** After a pass ran: marks it and describes it. */
  passRan(label: string, index: number, labels: readonly string[]): void {
    this.current = label;
    this.renderList(labels, index);
    const guide = PASS_GUIDE[label];
    this.stage.textContent = `${index + 1}/${labels.length} · ${guide?.stage ?? label}${this.timeText(label)}`;
    this.text.textContent = guide?.text ?? '';
    this.extra.textContent = '';
  }

  /** GPU times of the passes the stats measured [ms]. */
  noteTimes(timings: readonly { label: string; ms: number }[]): void {
    for (const t of timings) this.times.set(t.label, t.ms);
    if (this.current && this.times.has(this.current)) {
      const stage = this.stage.textContent ?? '';
      if (!stage.includes('GPU')) this.stage.textContent = `${stage}${this.timeText(this.current)}`;
    }
  }

  /** The voxel offsets after the sort: how many voxels hold how many particles. */
  showOffsets(grid: GridReadback): void {
    const counts = new Map<number, number>();
    let occupied = 0;
    const voxels = grid.cellStart.length - 1;
    for (let c = 0; c < voxels; c++) {
      const n = grid.cellStart[c + 1] - grid.cellStart[c];
      if (n === 0) continue;
      occupied++;
      const bin = Math.min(n, 4);
      counts.set(bin, (counts.get(bin) ?? 0) + 1);
    }
    const fmt = (n: number) => n.toLocaleString('en');
    const bins = [1, 2, 3, 4].map((b) => `${b === 4 ? '4+' : b}: ${fmt(counts.get(b) ?? 0)}`).join(' · ');
    this.extra.textContent = `voxel offsets: ${fmt(voxels)} voxels, ${fmt(occupied)} occupied; voxels holding 1, 2, 3, 4+ particles — ${bins}`;
  }

  reset(): void {
    this.current = null;
  }

  private timeText(label: string): string {
    const ms = this.times.get(label);
    return ms === undefined ? '' : ` · GPU ${ms.toFixed(2)} ms`;
  }

  private renderList(labels: readonly string[], index: number): void {
    const doc = this.element.ownerDocument;
    this.list.replaceChildren(
      ...labels.map((l, k) => {
        const span = doc.createElement('span');
        span.textContent = l;
        if (k === index) span.className = 'sph-pipeline-current';
        else if (k < index) span.className = 'sph-pipeline-done';
        return span;
      }),
    );
  }
}
