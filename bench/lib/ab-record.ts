/** What `npm run bench:ab` writes (bench/results/ab-*.json), as far as readers need it. */
export interface AbSummary {
  count: number;
  beforeUs: number;
  afterUs: number;
  /** after/before ms per step, one per round. */
  ratios: number[];
  medianRatio: number;
  passRatios: Record<string, number>;
  beforePassMs: Record<string, number>;
  afterPassMs: Record<string, number>;
}

export interface AbRecord {
  kind: 'step-ab';
  name: string;
  date: string;
  base: string;
  after: string;
  adapter: string;
  summary: AbSummary[];
}
