import { ACCELERATION_TERMS, PAIR_TERMS, type AccelerationTerm } from '../physics/pair-terms/index.ts';

export interface InspectorTerm {
  readonly key: AccelerationTerm;
  readonly label: string;
  readonly color: readonly [number, number, number];
}

const OWN_TERMS: Readonly<Record<'pressure' | 'gravity' | 'push', Omit<InspectorTerm, 'key'>>> = {
  pressure: { label: 'pressure', color: [0.35, 0.6, 1.0] },
  gravity: { label: 'gravity', color: [0.95, 0.95, 0.95] },
  push: { label: 'push', color: [0.3, 0.95, 0.95] },
};

/**
 * The acceleration terms the inspector draws as arrows and lists, in the order the inspect pass
 * writes them (ACCELERATION_TERMS), with their colours: the pair terms' from their descriptors.
 */
export const INSPECTOR_TERMS: readonly InspectorTerm[] = ACCELERATION_TERMS.map((key) => {
  const pairTerm = PAIR_TERMS.find((t) => t.id === key);
  return { key, ...(pairTerm ? { label: pairTerm.label, color: pairTerm.color } : OWN_TERMS[key as keyof typeof OWN_TERMS]) };
});

/** arrowColor(a) for the shader, from INSPECTOR_TERMS. */
export const ARROW_COLOR_WGSL = `fn arrowColor(a: u32) -> vec3f {
  switch a {
${INSPECTOR_TERMS.map(({ color }, k) => `    ${k === INSPECTOR_TERMS.length - 1 ? 'default' : `case ${k}u`}: { return vec3f(${color.map((c) => c.toFixed(3)).join(', ')}); }`).join('\n')}
  }
}
`;

