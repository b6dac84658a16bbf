import { mat4, vec3 } from 'gl-matrix';

/** An orbit camera: looks at `target` from `distance`, at azimuth `yaw` and elevation `pitch` [rad]. */
export interface OrbitPose {
  target: [number, number, number];
  distance: number;
  yaw: number;
  pitch: number;
  /** Vertical field of view [rad]. */
  fov: number;
}

export interface CameraMatrices {
  readonly view: mat4;
  readonly projection: mat4;
  readonly inverseProjection: mat4;
  readonly viewProjection: mat4;
  readonly eye: vec3;
  readonly near: number;
  readonly far: number;
}

const PITCH_LIMIT = Math.PI / 2 - 0.01;

export class OrbitCamera {
  pose: OrbitPose;

  constructor(pose: OrbitPose) {
    this.pose = { ...pose, target: [...pose.target] };
  }

  orbit(dYaw: number, dPitch: number): void {
    this.pose.yaw += dYaw;
    this.pose.pitch = Math.min(PITCH_LIMIT, Math.max(-PITCH_LIMIT, this.pose.pitch + dPitch));
  }

  /** Multiplies the distance by `factor` (> 1 moves away), within [minDistance, maxDistance]. */
  zoom(factor: number, minDistance = 1e-3, maxDistance = 1e3): void {
    this.pose.distance = Math.min(maxDistance, Math.max(minDistance, this.pose.distance * factor));
  }

  eye(): vec3 {
    const { target, distance, yaw, pitch } = this.pose;
    return vec3.fromValues(
      target[0] + distance * Math.cos(pitch) * Math.sin(yaw),
      target[1] + distance * Math.sin(pitch),
      target[2] + distance * Math.cos(pitch) * Math.cos(yaw),
    );
  }

  /** Matrices for an aspect ratio (width / height); WebGPU clip depth is [0, 1]. */
  matrices(aspect: number): CameraMatrices {
    const eye = this.eye();
    const view = mat4.lookAt(mat4.create(), eye, vec3.fromValues(...this.pose.target), vec3.fromValues(0, 1, 0));
    const near = Math.max(1e-4, this.pose.distance * 0.02);
    const far = this.pose.distance * 20;
    const projection = mat4.perspectiveZO(mat4.create(), this.pose.fov, aspect, near, far);
    const inverseProjection = mat4.invert(mat4.create(), projection);
    if (!inverseProjection) throw new Error('the projection matrix is singular');
    const viewProjection = mat4.multiply(mat4.create(), projection, view);
    return { view, projection, inverseProjection, viewProjection, eye, near, far };
  }
}

/** A pose that frames a box: looking at its centre, far enough that the box fits the view. */
export function framingPose(min: readonly number[], max: readonly number[], yaw = 0.5, pitch = 0.35, fov = 0.8): OrbitPose {
  const target: [number, number, number] = [0, 1, 2].map((a) => (min[a] + max[a]) / 2) as [number, number, number];
  const radius = 0.5 * Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
  return { target, distance: (radius / Math.sin(fov / 2)) * 1.05, yaw, pitch, fov };
}
