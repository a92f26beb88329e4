// Muscle force colour scale: 0 N = grey-blue, the run's largest muscle force = red, linear in sRGB
// between them so the CSS gradient of the legend shows exactly the same colours.
import * as THREE from 'three';

export const FORCE_COLOR_ZERO = 0x7088a8;
export const FORCE_COLOR_MAX = 0xe02020;
const c0 = new THREE.Color().setHex(FORCE_COLOR_ZERO).getRGB(new THREE.Color(), THREE.SRGBColorSpace);
const c1 = new THREE.Color().setHex(FORCE_COLOR_MAX).getRGB(new THREE.Color(), THREE.SRGBColorSpace);

// Writes the colour of `force` (N, tension positive; compression shown as 0) into `out`; no allocation.
export function forceColor(force, maxForce, out) {
  const t = maxForce > 0 ? Math.min(Math.max(force / maxForce, 0), 1) : 0;
  return out.setRGB(c0.r + (c1.r - c0.r) * t, c0.g + (c1.g - c0.g) * t, c0.b + (c1.b - c0.b) * t, THREE.SRGBColorSpace);
}

export const cssHex = (hex) => '#' + hex.toString(16).padStart(6, '0');
