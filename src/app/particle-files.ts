/**
 * The particles of one step as files for other tools: PLY (binary, for Blender, MeshLab, Open3D and
 * Python's plyfile), CSV (spreadsheets, pandas) and VTK's XML PolyData (.vtp, for ParaView), as the
 * reference simulators write them. DOM-free: the page wraps the bytes in a Blob. Every value is the
 * GPU's float32 as it is; the text formats write each with the shortest decimal that reads back to
 * the same float32.
 */

export const PARTICLE_FILE_FORMATS = ['ply', 'csv', 'vtp'] as const;
export type ParticleFileFormat = (typeof PARTICLE_FILE_FORMATS)[number];

/** The media type of each format (the Blob's type). */
export const PARTICLE_FILE_TYPES: Readonly<Record<ParticleFileFormat, string>> = { ply: 'application/octet-stream', csv: 'text/csv', vtp: 'application/xml' };

/** What each format is for, as the panel's download buttons say it. */
export const PARTICLE_FILE_LABELS: Readonly<Record<ParticleFileFormat, string>> = {
  ply: 'PLY (binary: Blender, MeshLab, Python)',
  csv: 'CSV (spreadsheets, pandas)',
  vtp: 'VTK PolyData (ParaView)',
};

/** One step's particles, in one order. */
export interface ParticleTable {
  readonly count: number;
  /** xyzw per particle [m] (w unused). */
  readonly positions: Float32Array;
  /** xyzw per particle [m/s] (w unused). */
  readonly velocities: Float32Array;
  /** Each particle's index in the initial fill (it follows the particle through every sort). */
  readonly ids: Uint32Array;
  /** [kg/m³] */
  readonly density: Float32Array;
  /** The pressure the solver applied [Pa]. */
  readonly pressure: Float32Array;
  /** Simulated time of the step [s], and a line saying what was simulated (scene, solver). */
  readonly time: number;
  readonly description: string;
}

/** The columns every format writes, in order: a name and the value of particle i. */
const COLUMNS: readonly { readonly name: string; readonly value: (t: ParticleTable, i: number) => number }[] = [
  { name: 'x', value: (t, i) => t.positions[4 * i] },
  { name: 'y', value: (t, i) => t.positions[4 * i + 1] },
  { name: 'z', value: (t, i) => t.positions[4 * i + 2] },
  { name: 'vx', value: (t, i) => t.velocities[4 * i] },
  { name: 'vy', value: (t, i) => t.velocities[4 * i + 1] },
  { name: 'vz', value: (t, i) => t.velocities[4 * i + 2] },
  { name: 'density', value: (t, i) => t.density[i] },
  { name: 'pressure', value: (t, i) => t.pressure[i] },
];

/** A float32 in the fewest digits that read back to the same float32 (a double's shortest form can be longer). */
export function float32Text(value: number): string {
  const f = Math.fround(value);
  if (Object.is(f, -0)) return '-0'; // String(-0) is "0"
  for (let digits = 6; digits < 9; digits++) {
    const text = f.toPrecision(digits);
    if (Math.fround(Number(text)) === f) return String(Number(text));
  }
  return String(Number(f.toPrecision(9)));
}

/** The file's bytes (PLY) or text (CSV, VTP). */
export function particleFile(format: ParticleFileFormat, table: ParticleTable): Uint8Array<ArrayBuffer> | string {
  switch (format) {
    case 'ply':
      return plyFile(table);
    case 'csv':
      return csvFile(table);
    case 'vtp':
      return vtpFile(table);
  }
}

/** Binary little-endian PLY: a vertex element of the columns as float32, then the id as uint32. */
function plyFile(t: ParticleTable): Uint8Array<ArrayBuffer> {
  const header =
    ['ply', 'format binary_little_endian 1.0', `comment ${t.description}`, `comment time ${t.time} s`, `element vertex ${t.count}`, ...COLUMNS.map((c) => `property float ${c.name}`), 'property uint id', 'end_header'].join('\n') +
    '\n';
  const head = new TextEncoder().encode(header);
  const record = 4 * (COLUMNS.length + 1);
  const bytes = new Uint8Array(head.length + record * t.count);
  bytes.set(head);
  const view = new DataView(bytes.buffer, head.length);
  for (let i = 0; i < t.count; i++) {
    COLUMNS.forEach((c, k) => view.setFloat32(i * record + 4 * k, c.value(t, i), true));
    view.setUint32(i * record + 4 * COLUMNS.length, t.ids[i], true);
  }
  return bytes;
}

function csvFile(t: ParticleTable): string {
  const lines = [`# ${t.description}, t = ${t.time} s`, ['id', ...COLUMNS.map((c) => c.name)].join(',')];
  for (let i = 0; i < t.count; i++) lines.push([String(t.ids[i]), ...COLUMNS.map((c) => float32Text(c.value(t, i)))].join(','));
  return `${lines.join('\n')}\n`;
}

/** VTK XML PolyData, ASCII: the points, one vertex cell each, and the rest as point data. */
function vtpFile(t: ParticleTable): string {
  const values = (f: (i: number) => string) => Array.from({ length: t.count }, (_, i) => f(i)).join(' ');
  const column = (name: string) => COLUMNS.find((c) => c.name === name)!;
  const scalar = (name: string) => `        <DataArray type="Float32" Name="${name}" format="ascii">${values((i) => float32Text(column(name).value(t, i)))}</DataArray>`;
  const vector = (names: readonly string[]) => values((i) => names.map((n) => float32Text(column(n).value(t, i))).join(' '));
  return `<?xml version="1.0"?>
<!-- ${t.description}, t = ${t.time} s -->
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="${t.count}" NumberOfVerts="${t.count}" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="0">
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">${vector(['x', 'y', 'z'])}</DataArray>
      </Points>
      <Verts>
        <DataArray type="Int32" Name="connectivity" format="ascii">${values(String)}</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">${values((i) => String(i + 1))}</DataArray>
      </Verts>
      <PointData Scalars="density" Vectors="velocity">
        <DataArray type="Float32" Name="velocity" NumberOfComponents="3" format="ascii">${vector(['vx', 'vy', 'vz'])}</DataArray>
${scalar('density')}
${scalar('pressure')}
        <DataArray type="UInt32" Name="id" format="ascii">${values((i) => String(t.ids[i]))}</DataArray>
      </PointData>
    </Piece>
  </PolyData>
</VTKFile>
`;
}
