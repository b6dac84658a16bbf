/** npm run docs: regenerates the README's parameter table from the schema. */
import { readFileSync, writeFileSync } from 'node:fs';
import { withParameterTable } from './readme-params.ts';

const path = new URL('../README.md', import.meta.url);
writeFileSync(path, withParameterTable(readFileSync(path, 'utf8')));
console.log('docs: README.md parameter table regenerated');
