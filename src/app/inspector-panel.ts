import { formatNumber } from '../params/format.ts';
import { INSPECTOR_TERMS } from '../render/inspector-terms.ts';
import type { Inspection } from '../sim/simulation.ts';

const css = (rgb: readonly number[]) => `rgb(${rgb.map((c) => Math.round(255 * c)).join(', ')})`;
const vec = (v: readonly number[], digits = 3) => `(${v.map((c) => formatNumber(c, digits)).join(', ')})`;
const norm = (v: readonly number[]) => Math.hypot(...v);

/**
 * The inspector's panel: the inspected particle's id, sorted slot, voxel, neighbour count, density,
 * pressure and each acceleration with its units and arrow colour (src/render/inspector-terms.ts),
 * from the last step's inspection (src/sim/passes/inspect.ts). Its × stops inspecting.
 */
export class InspectorPanel {
  readonly element: HTMLElement;
  private readonly body: HTMLElement;

  constructor(
    doc: Document,
    private readonly restDensity: () => number,
    close: () => void,
  ) {
    this.element = doc.createElement('div');
    this.element.className = 'sph-inspector';
    this.element.hidden = true;
    const head = doc.createElement('div');
    head.className = 'sph-inspector-head';
    const title = doc.createElement('span');
    title.textContent = 'inspector';
    const closeButton = doc.createElement('button');
    closeButton.className = 'sph-close';
    closeButton.textContent = '×';
    closeButton.title = 'stop inspecting (inspect = −1)';
    closeButton.addEventListener('click', close);
    head.append(title, closeButton);
    this.body = doc.createElement('div');
    this.element.append(head, this.body);
  }

  /** The text shown now (tests read it). */
  get text(): string {
    return this.element.hidden ? '' : this.body.textContent ?? '';
  }

  /** Shows the inspection; `id` is the particle asked for (null: hides the panel). */
  update(id: number | null, inspection: Inspection | null): void {
    this.element.hidden = id === null;
    if (id === null) return;
    const doc = this.element.ownerDocument;
    const rows: string[][] = [];
    if (!inspection || inspection.id !== id) {
      this.body.replaceChildren(line(doc, `particle ${id}: its values appear after the next step (press → to step)`));
      return;
    }
    const i = inspection;
    const rho0 = this.restDensity();
    rows.push([`particle ${i.id}`, `slot ${i.slot} after the sort`]);
    rows.push([`voxel ${vec(i.voxel)}`, `searched ±${i.searchRadius} voxels of ${formatNumber(1000 * i.cellSize)} mm`]);
    const listed = i.neighbours.length === i.neighbourCount ? `${i.neighbourCount}` : `${i.neighbourCount} (more than the list holds)`;
    rows.push([`neighbours ${listed}`, `within h = ${formatNumber(1000 * i.h)} mm`]);
    rows.push([`density ${formatNumber(i.density, 5)} kg/m³`, `ρ/ρ0 − 1 = ${formatNumber(100 * (i.density / rho0 - 1))} %`]);
    rows.push([i.pressure === null ? 'pressure: from the solves' : `pressure ${formatNumber(i.pressure)} Pa`, `|v| ${formatNumber(norm(i.velocity))} m/s`]);
    const table = doc.createElement('table');
    const header = doc.createElement('tr');
    for (const text of ['acceleration', '|a| [m/s²]', '(x, y, z)']) header.append(cell(doc, 'th', text));
    table.append(header);
    for (const term of INSPECTOR_TERMS) {
      const a = i.accelerations[term.key];
      const row = doc.createElement('tr');
      const name = cell(doc, 'td', '');
      const swatch = doc.createElement('span');
      swatch.className = 'sph-swatch';
      swatch.style.background = css(term.color);
      const label = term.key === 'pressure' && i.solver !== 'wcsph' ? (i.solver === 'dfsph' ? 'pressure (the solves)' : 'pressure (the constraint)') : term.label;
      name.append(swatch, label);
      row.append(name, cell(doc, 'td', formatNumber(norm(a))), cell(doc, 'td', vec(a)));
      table.append(row);
    }
    const g = norm(i.accelerations.gravity);
    this.body.replaceChildren(
      ...rows.map((r) => line(doc, r.join(' · '))),
      table,
      line(doc, `arrows: h per ${formatNumber(g > 0 ? g : 9.81)} m/s², at most 4 h`),
    );
  }
}

function line(doc: Document, text: string): HTMLElement {
  const div = doc.createElement('div');
  div.textContent = text;
  return div;
}

function cell(doc: Document, tag: 'td' | 'th', text: string): HTMLElement {
  const c = doc.createElement(tag);
  c.textContent = text;
  return c;
}
