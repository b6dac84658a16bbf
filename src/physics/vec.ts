/** A 3-vector as plain data (scene files, parameters). Hot loops use flat typed arrays instead. */
export type Vec3 = readonly [number, number, number];

/** An axis-aligned box in metres. */
export interface Box {
  readonly min: Vec3;
  readonly max: Vec3;
}

export function boxSize(box: Box): [number, number, number] {
  return [box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]];
}
