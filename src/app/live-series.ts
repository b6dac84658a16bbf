import type { LiveError } from './live-validation.ts';

/**
 * The live validation's readings since the last reset, as a time series a student takes into a
 * spreadsheet or pandas: one row per reading (every 500 ms of wall time while the statistics are
 * shown), one column per measure, named with its unit. DOM-free.
 */
export class LiveSeries {
  private header: string[] | null = null;
  private kind: LiveError['kind'] | null = null;
  private readonly rows: number[][] = [];

  /** Readings kept at most (at two a second, about 14 hours); the oldest go first. */
  static readonly MAX_ROWS = 100_000;

  get length(): number {
    return this.rows.length;
  }

  /** The columns, or null before the first reading. */
  get columns(): readonly string[] | null {
    return this.header;
  }

  add(reading: LiveError): void {
    const { columns, values } = seriesRow(reading);
    // A reading of another kind, or of other bodies, starts the table again: rows must match the header.
    if (this.kind !== reading.kind || this.header?.join() !== columns.join()) this.clear();
    this.kind = reading.kind;
    this.header = columns;
    this.rows.push(values);
    if (this.rows.length > LiveSeries.MAX_ROWS) this.rows.shift();
  }

  clear(): void {
    this.header = null;
    this.kind = null;
    this.rows.length = 0;
  }

  /** The table as CSV: a header row, then one row per reading, each number in the fewest digits that read back to it. */
  csv(): string {
    if (!this.header) return '';
    return [this.header.join(','), ...this.rows.map((r) => r.map((v) => (Number.isFinite(v) ? String(v) : '')).join(','))].join('\n') + '\n';
  }
}

/** One reading as column names and values, its simulated time first. */
export function seriesRow(e: LiveError): { columns: string[]; values: number[] } {
  switch (e.kind) {
    case 'dam-break':
      return {
        columns: ['t_s', 'T', 'Z', 'Z_martin_moyce_1952', 'column_height_m'],
        values: [e.time, e.T, e.Z, e.experimentZ ?? Number.NaN, e.columnHeight],
      };
    case 'hydrostatic':
      return {
        columns: ['t_s', 'pressure_L2', 'pressure_gradient_ratio', 'density_max_kg_m3', 'density_mean_kg_m3', 'mean_speed_m_s'],
        values: [e.time, e.pressureL2, e.gradientRatio, e.densityMax, e.densityMean, e.meanSpeed],
      };
    case 'bodies': {
      const columns = ['t_s'];
      const values = [e.time];
      for (const b of e.bodies) {
        const name = b.label.replace(/[^A-Za-z0-9]+/g, '_');
        columns.push(`${name}_Fx_N`, `${name}_Fy_N`, `${name}_Fz_N`, `${name}_Tx_Nm`, `${name}_Ty_Nm`, `${name}_Tz_Nm`, `${name}_y_m`, `${name}_speed_m_s`);
        values.push(...b.force, ...b.torque, b.height, b.speed);
      }
      return { columns, values };
    }
  }
}
