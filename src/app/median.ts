import { median } from '../validation/statistics.ts';

/** The median of the last `size` values pushed. */
export class RollingMedian {
  private readonly values: number[] = [];

  constructor(private readonly size: number) {}

  push(value: number): void {
    this.values.push(value);
    if (this.values.length > this.size) this.values.shift();
  }

  clear(): void {
    this.values.length = 0;
  }

  /** 0 before the first value. */
  get value(): number {
    return this.values.length > 0 ? median(this.values) : 0;
  }
}
