import { readFileSync } from 'node:fs';
import { expect, it } from 'vitest';
import { withParameterTable } from '../../scripts/readme-params.ts';

it('the README parameter table is the one the schema generates (npm run docs)', () => {
  const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
  expect(readme).toBe(withParameterTable(readme));
});

it('the README opens with the demo and test commands', () => {
  const head = readFileSync(new URL('../../README.md', import.meta.url), 'utf8').split('\n').slice(0, 10).join('\n');
  expect(head).toContain('npm install && npm run dev');
  expect(head).toContain('npm install && npm test');
});

it('the README stays a short page for users (at most 200 lines; details go to docs/)', () => {
  const lines = readFileSync(new URL('../../README.md', import.meta.url), 'utf8').trimEnd().split('\n').length;
  expect(lines).toBeLessThanOrEqual(200);
});
