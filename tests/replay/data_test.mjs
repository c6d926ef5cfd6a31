// The replay page's pure helpers (replay/src/data.js), under `node --test`.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { decodeFloats, sampleAt, strikeTime, formatNumber, layoutLabels } from '../../replay/src/data.js';

test('decodeFloats reads little-endian float32 base64', () => {
  const values = new Float32Array([0, 1.5, -2.25, 1e-3]);
  const base64 = Buffer.from(values.buffer).toString('base64');
  assert.deepEqual(Array.from(decodeFloats(base64)), Array.from(values));
});

test('sampleAt finds the samples either side and the fraction between', () => {
  const times = [0, 0.01, 0.02, 0.03];
  assert.deepEqual(sampleAt(times, 0.02), { k: 2, next: 3, alpha: 0 });
  const mid = sampleAt(times, 0.015);
  assert.equal(mid.k, 1);
  assert.equal(mid.next, 2);
  assert.ok(Math.abs(mid.alpha - 0.5) < 1e-9);
  assert.deepEqual(sampleAt(times, -1), { k: 0, next: 0, alpha: 0 });
  assert.deepEqual(sampleAt(times, 9), { k: 3, next: 3, alpha: 0 });
});

test('strikeTime is the first contact, else the start', () => {
  assert.equal(strikeTime({ t_contact_s: 1.6, at_s: 1.0 }), 1.6);
  assert.equal(strikeTime({ t_contact_s: null, at_s: 1.0 }), 1.0);
});

test('formatNumber drops trailing zeros', () => {
  assert.equal(formatNumber(0.1400001, 3), '0.14');
  assert.equal(formatNumber(2, 3), '2');
  assert.equal(formatNumber(null), '-');
  assert.equal(formatNumber('hit'), 'hit');
});

test('layoutLabels leaves no two labels overlapping', () => {
  // Five labels on nearly the same spot, as hits in one exchange give.
  const labels = [0, 1, 2, 3, 4].map((i) => ({ x: 100 + i, y: 50 + i, width: 60, height: 16 }));
  const placed = layoutLabels(labels);
  for (let a = 0; a < placed.length; ++a) {
    for (let b = a + 1; b < placed.length; ++b) {
      const p = placed[a], q = placed[b];
      const overlap = p.x < q.x + q.width && q.x < p.x + p.width && p.y < q.y + q.height && q.y < p.y + p.height;
      assert.ok(!overlap, `labels ${a} and ${b} overlap`);
    }
  }
  assert.deepEqual(placed[0], { x: 100, y: 50, width: 60, height: 16 });  // the first stays put
});
