// Pure helpers on the recorded fight (no DOM, no three.js): unit-testable in Node.

// The base64 of little-endian float32 values, as naobox writes them.
export function decodeFloats(base64) {
  const binary = atob(base64);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return new Float32Array(bytes.buffer);
}

// The samples either side of time t (s) in the ascending times, and how far
// between them t lies: alpha 0 at sample k, 1 at sample next.
export function sampleAt(times, t) {
  let lo = 0, hi = times.length - 1;
  if (t <= times[0]) return { k: 0, next: 0, alpha: 0 };
  if (t >= times[hi]) return { k: hi, next: hi, alpha: 0 };
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  const span = times[hi] - times[lo];
  return { k: lo, next: hi, alpha: span > 0 ? (t - times[lo]) / span : 0 };
}

// When a strike is best looked at: its first contact, else its start.
export function strikeTime(strike) {
  return strike.t_contact_s ?? strike.at_s;
}

// At most `digits` decimals, no trailing zeros (as naobox prints numbers).
export function formatNumber(value, digits = 3) {
  if (value === null || value === undefined) return '-';
  if (typeof value !== 'number') return String(value);
  return Number(value.toFixed(digits)).toString();
}

// Screen labels moved down, then up, until none overlaps another: greedy in
// the given order, deterministic. Each label: {x, y, width, height}; returns
// the placed top-left corners.
export function layoutLabels(labels, gap = 2) {
  const placed = [];
  for (const label of labels) {
    let y = label.y;
    for (let tries = 0; tries < 64; ++tries) {
      const clash = placed.find((p) => label.x < p.x + p.width && p.x < label.x + label.width &&
                                       y < p.y + p.height + gap && p.y < y + label.height + gap);
      if (!clash) break;
      y = clash.y + clash.height + gap;
    }
    placed.push({ x: label.x, y, width: label.width, height: label.height });
  }
  return placed;
}
