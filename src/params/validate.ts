import { PARAMS, PARAM_KEYS, describeRange, type ParamKey, type ParamSpec, type ParamValues } from './schema.ts';

/** A rejected value: names the parameter and what it accepts. The previous value stays. */
export interface ParamError {
  readonly key: string;
  readonly message: string;
}

export type Checked<T> = { ok: true; value: T } | { ok: false; error: ParamError };

const TRUE = new Set(['', '1', 'true', 'yes', 'on']);
const FALSE = new Set(['0', 'false', 'no', 'off']);

function reject(key: string, message: string): { ok: false; error: ParamError } {
  return { ok: false, error: { key, message } };
}

/** Checks a value from the UI, the API or an attribute (already typed, or a string to parse). */
export function checkValue<K extends ParamKey>(key: K, input: unknown): Checked<ParamValues[K]> {
  const spec: ParamSpec = PARAMS[key];
  const accepted = `${spec.label} (${key}) accepts ${describeRange(key)}`;
  if (spec.kind === 'number') {
    const value = typeof input === 'string' ? (input.trim() === '' ? NaN : Number(input)) : input;
    if (typeof value !== 'number' || !Number.isFinite(value)) return reject(key, `${key}=${String(input)} is not a number; ${accepted}.`);
    if (spec.integer && !Number.isInteger(value)) return reject(key, `${key}=${value} is not a whole number; ${accepted}.`);
    if (value < spec.min || value > spec.max) return reject(key, `${key}=${value} is out of range; ${accepted}.`);
    return { ok: true, value: value as ParamValues[K] };
  }
  if (spec.kind === 'boolean') {
    if (typeof input === 'boolean') return { ok: true, value: input as ParamValues[K] };
    const text = String(input).trim().toLowerCase();
    if (TRUE.has(text)) return { ok: true, value: true as ParamValues[K] };
    if (FALSE.has(text)) return { ok: true, value: false as ParamValues[K] };
    return reject(key, `${key}=${String(input)} is not a yes/no value; ${accepted}.`);
  }
  if (typeof input === 'string' && spec.options.includes(input)) return { ok: true, value: input as ParamValues[K] };
  return reject(key, `${key}=${String(input)} is not a known option; ${accepted}.`);
}

export function isParamKey(key: string): key is ParamKey {
  return (PARAM_KEYS as string[]).includes(key);
}

/**
 * Checks (name, value) pairs from any source (URL, attributes, API, `npm run shot` flags): valid
 * values are returned, every invalid or unknown one gives an error naming it; nothing is clamped,
 * an invalid value leaves the previous one in force.
 */
export function checkValues(entries: Iterable<readonly [string, unknown]>): { values: Partial<ParamValues>; errors: ParamError[] } {
  const values: Partial<Record<ParamKey, unknown>> = {};
  const errors: ParamError[] = [];
  for (const [key, raw] of entries) {
    if (!isParamKey(key)) {
      errors.push({ key, message: `unknown parameter "${key}"; known parameters: ${PARAM_KEYS.join(', ')}.` });
      continue;
    }
    const checked = checkValue(key, raw);
    if (checked.ok) values[key] = checked.value;
    else errors.push(checked.error);
  }
  return { values: values as Partial<ParamValues>, errors };
}

/** URL parameters (or attributes), checked as checkValues does. */
/**
 * Checks a query string's or the attributes' (name, value) pairs. A name given more than once
 * gets a note naming its values and the one used (the last valid one, as for any source).
 */
export function parseParams(entries: Iterable<[string, string]>): { values: Partial<ParamValues>; errors: ParamError[]; notes: string[] } {
  const list = [...entries];
  const checked = checkValues(list);
  const given = new Map<string, string[]>();
  for (const [key, raw] of list) given.set(key, [...(given.get(key) ?? []), raw]);
  const notes: string[] = [];
  for (const [key, raws] of given) {
    const used = checked.values[key as ParamKey];
    if (raws.length > 1 && used !== undefined) notes.push(`"${key}" is given ${raws.length} times (${raws.map((r) => `${key}=${r}`).join(', ')}): ${key}=${String(used)} is used.`);
  }
  return { ...checked, notes };
}

/** The query string that reproduces `values`: the scene, plus every value that differs from `defaults`. */
export function toQueryString(values: ParamValues, defaults: ParamValues): string {
  const query = new URLSearchParams();
  for (const key of PARAM_KEYS) {
    const v = values[key];
    if (key !== 'scene' && v === defaults[key]) continue;
    query.set(key, typeof v === 'boolean' ? (v ? '1' : '0') : String(v));
  }
  return query.toString();
}
