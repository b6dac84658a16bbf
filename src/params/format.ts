/**
 * Numbers as a reader takes them in, for every message, label and generated table: a whole number
 * in full (16384, 4294967295, 1000000), any other to `significant` digits without trailing zeros
 * (1/30 → 0.0333, 2e-4 → 0.0002, 9.81, 1234.5 → 1235), in exponent form only below 1e-6 (1e-7).
 * The digits are those of the schema's values: its defaults and bounds all read exactly at three.
 */
export function formatNumber(value: number, significant = 3): string {
  if (!Number.isFinite(value)) return String(value);
  if (Number.isInteger(value) && Math.abs(value) < 1e21) return String(value);
  const magnitude = Math.floor(Math.log10(Math.abs(value)));
  if (magnitude >= significant - 1) return String(Math.round(value));
  if (magnitude < -6) return value.toExponential(significant - 1).replace(/\.?0+e/, 'e');
  return trimZeros(value.toFixed(significant - 1 - magnitude));
}

function trimZeros(fixed: string): string {
  return fixed.includes('.') ? fixed.replace(/\.?0+$/, '') : fixed;
}
