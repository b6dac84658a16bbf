/** The acceleration terms the inspector draws as arrows and lists, in shaders/inspector.wgsl's order, with their colours. */
export const INSPECTOR_TERMS = [
  { key: 'pressure', label: 'pressure', color: [0.35, 0.6, 1.0] },
  { key: 'viscosity', label: 'viscosity', color: [0.3, 0.95, 0.4] },
  { key: 'artificial', label: 'artificial viscosity', color: [1.0, 0.35, 0.9] },
  { key: 'gravity', label: 'gravity', color: [0.95, 0.95, 0.95] },
  { key: 'push', label: 'push', color: [0.3, 0.95, 0.95] },
] as const;

/** arrowColor(a) for the shader, from INSPECTOR_TERMS. */
export const ARROW_COLOR_WGSL = `fn arrowColor(a: u32) -> vec3f {
  switch a {
${INSPECTOR_TERMS.map(({ color }, k) => `    ${k === INSPECTOR_TERMS.length - 1 ? 'default' : `case ${k}u`}: { return vec3f(${color.map((c) => c.toFixed(3)).join(', ')}); }`).join('\n')}
  }
}
`;

