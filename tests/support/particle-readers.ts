/**
 * Small readers of the particle files (src/app/particle-files.ts) for the round-trip tests: each
 * parses what it needs of its format from the bytes alone (header, columns, arrays), not from the
 * writer's code, and gives the columns as float32 by name and the ids.
 */
export interface ReadParticles {
  readonly count: number;
  readonly ids: Uint32Array;
  readonly columns: Readonly<Record<string, Float32Array>>;
}

export function readPly(bytes: Uint8Array): ReadParticles {
  const marker = new TextEncoder().encode('end_header\n');
  let end = -1;
  for (let i = 0; i + marker.length <= bytes.length && end < 0; i++) if (marker.every((b, k) => bytes[i + k] === b)) end = i + marker.length;
  if (end < 0) throw new Error('PLY: no end_header');
  const header = new TextDecoder().decode(bytes.subarray(0, end)).split('\n');
  if (header[0] !== 'ply' || header[1] !== 'format binary_little_endian 1.0') throw new Error(`PLY: not binary little-endian: ${header.slice(0, 2).join(' / ')}`);
  const count = Number(header.find((l) => l.startsWith('element vertex '))!.split(' ')[2]);
  const properties = header.filter((l) => l.startsWith('property ')).map((l) => ({ type: l.split(' ')[1], name: l.split(' ')[2] }));
  const size = (type: string) => (type === 'float' || type === 'uint' ? 4 : NaN);
  const record = properties.reduce((s, p) => s + size(p.type), 0);
  const view = new DataView(bytes.buffer, bytes.byteOffset + end, count * record);
  const columns: Record<string, Float32Array> = {};
  const ids = new Uint32Array(count);
  let offset = 0;
  for (const p of properties) {
    if (p.type === 'float') columns[p.name] = Float32Array.from({ length: count }, (_, i) => view.getFloat32(i * record + offset, true));
    else if (p.name === 'id') for (let i = 0; i < count; i++) ids[i] = view.getUint32(i * record + offset, true);
    offset += size(p.type);
  }
  return { count, ids, columns };
}

export function readCsv(text: string): ReadParticles {
  const rows = text.split('\n').filter((l) => l !== '' && !l.startsWith('#'));
  const names = rows[0].split(',');
  const data = rows.slice(1).map((r) => r.split(','));
  const columns: Record<string, Float32Array> = {};
  names.forEach((name, k) => {
    if (name !== 'id') columns[name] = Float32Array.from(data, (r) => Number(r[k]));
  });
  return { count: data.length, ids: Uint32Array.from(data, (r) => Number(r[names.indexOf('id')])), columns };
}

export function readVtp(text: string): ReadParticles {
  const count = Number(/NumberOfPoints="(\d+)"/.exec(text)![1]);
  const arrays = [...text.matchAll(/<DataArray ([^>]*)>([^<]*)<\/DataArray>/g)].map((m) => ({ attributes: m[1], values: m[2].trim().split(/\s+/).map(Number) }));
  const named = (name: string) => arrays.find((a) => a.attributes.includes(`Name="${name}"`))!.values;
  const points = arrays.find((a) => !a.attributes.includes('Name='))!.values;
  const velocity = named('velocity');
  const component = (values: number[], c: number) => Float32Array.from({ length: count }, (_, i) => values[3 * i + c]);
  return {
    count,
    ids: Uint32Array.from(named('id')),
    columns: {
      x: component(points, 0),
      y: component(points, 1),
      z: component(points, 2),
      vx: component(velocity, 0),
      vy: component(velocity, 1),
      vz: component(velocity, 2),
      density: Float32Array.from(named('density')),
      pressure: Float32Array.from(named('pressure')),
    },
  };
}
