// The replay's controls: play and pause, the time scrubber, speed, camera,
// the timeline strip of strikes and knockdowns, a strike's details on click,
// and the hit labels over the 3-D view.
import { formatNumber, layoutLabels, strikeTime } from './data.js';

const css = `
body { font: 13px/1.35 system-ui, sans-serif; color: #e8e8ea; }
.nb-overlay { position: fixed; left: 10px; top: 8px; text-shadow: 0 1px 2px #000; pointer-events: none; }
.nb-overlay b { font-size: 15px; }
.nb-bar { position: fixed; left: 0; right: 0; bottom: 0; padding: 6px 10px 8px; background: rgba(20,21,26,0.88); }
.nb-row { display: flex; gap: 10px; align-items: center; }
.nb-row input[type=range] { flex: 1; }
.nb-bar button, .nb-bar select { background: #3a3d48; color: inherit; border: 1px solid #555; border-radius: 4px; padding: 2px 8px; font: inherit; }
.nb-strip { position: relative; height: 22px; margin: 0 0 4px; background: #1b1c22; border-radius: 3px; cursor: pointer; }
.nb-mark { position: absolute; top: 2px; width: 10px; height: 18px; margin-left: -5px; border-radius: 2px; }
.nb-mark.red { background: #db2924; } .nb-mark.blue { background: #295ce0; }
.nb-mark.down { background: none; color: #fc3; font-weight: bold; width: 14px; margin-left: -7px; text-align: center; }
.nb-mark.missed { opacity: 0.45; }
.nb-details { position: fixed; right: 10px; top: 8px; max-width: 340px; background: rgba(20,21,26,0.9); border-radius: 6px; padding: 8px 10px; display: none; }
.nb-details table { border-collapse: collapse; } .nb-details td { padding: 0 6px 0 0; vertical-align: top; }
.nb-details td:first-child { color: #aab; }
.nb-label { position: fixed; white-space: nowrap; color: #111; background: #fde61a; padding: 0 4px; border-radius: 3px; font-size: 12px; pointer-events: none; }
`;

function element(tag, attributes = {}, parent = document.body) {
  const e = document.createElement(tag);
  Object.assign(e, attributes);
  parent.appendChild(e);
  return e;
}

const kDetailFields = [
  ['robot', 'robot'], ['kind', 'kind'], ['limb', 'limb'], ['target', 'target'], ['planner', 'planner'],
  ['timing', 'timing'], ['result', 'result'], ['plan_status', 'plan status'], ['struck_link', 'struck link'],
  ['t_contact_s', 'first contact (s)'], ['impact_impulse_kg_m_s', 'impact impulse (N s)'],
  ['impact_duration_s', 'impact duration (s)'], ['peak_force_n', 'peak force (N)'],
  ['push_impulse_kg_m_s', 'push impulse (N s)'], ['fist_speed_m_s', 'striking point speed (m/s)'],
  ['limb_momentum_kg_m_s', 'limb momentum (kg m/s)'], ['closing_speed_m_s', 'closing speed (m/s)'],
];

export function buildUi(data, api) {
  element('style', { textContent: css }, document.head);
  const overlay = element('div', { className: 'nb-overlay' });
  element("b", { textContent: data.title }, overlay);
  element('br', {}, overlay);
  const clock = element('span', {}, overlay);

  const details = element('div', { className: 'nb-details' });
  const bar = element('div', { className: 'nb-bar' });
  const strip = element('div', { className: 'nb-strip', title: 'strikes (red, blue) and knockdowns: click one' }, bar);
  const row = element('div', { className: 'nb-row' }, bar);
  const play = element('button', { textContent: 'Play', title: 'play / pause (space)' }, row);
  const scrub = element('input', { type: 'range', min: 0, max: api.duration, step: 0.001, value: 0 }, row);
  const timeText = element('span', {}, row);
  element('span', { textContent: 'speed' }, row);
  const speed = element('select', {}, row);
  for (const s of [0.05, 0.1, 0.25, 0.5, 1, 2]) element('option', { value: s, textContent: `${s}x`, selected: s === 1 }, speed);
  element('span', { textContent: 'camera' }, row);
  const cameraSelect = element('select', {}, row);
  element('option', { value: 'run', textContent: `${data.camera} (as the frames)` }, cameraSelect);
  element('option', { value: 'orbit', textContent: 'orbit (drag, wheel)' }, cameraSelect);

  play.onclick = () => (play.textContent === 'Pause' ? api.pause() : api.play());
  scrub.oninput = () => {
    api.pause();
    api.seek(Number(scrub.value));
  };
  speed.onchange = () => api.setSpeed(Number(speed.value));
  cameraSelect.onchange = () => (cameraSelect.value === 'run' ? api.useRunCamera() : undefined);
  window.addEventListener('keydown', (e) => {
    if (e.code === 'Space') {
      e.preventDefault();
      play.onclick();
    }
  });

  const percent = (t) => `${(100 * t) / api.duration}%`;
  api.strikes.forEach((s, i) => {
    const mark = element('div', {
      className: `nb-mark ${s.robot}${s.t_contact_s === null ? ' missed' : ''}`,
      title: `${s.robot} ${s.kind}: ${s.result}, impact ${formatNumber(s.impact_impulse_kg_m_s)} N s`,
    }, strip);
    mark.style.left = percent(strikeTime(s));
    mark.dataset.strike = i;
    mark.onclick = (e) => {
      e.stopPropagation();
      api.seekStrike(i);
      showDetails(s);
    };
  });
  for (const [robot, r] of Object.entries(data.report.robots)) {
    if (r.fell_at_s === null || r.fell_at_s === undefined) continue;
    const mark = element('div', { className: 'nb-mark down', textContent: 'x', title: `${robot} down at ${formatNumber(r.fell_at_s)} s` }, strip);
    mark.style.left = percent(r.fell_at_s);
  }
  strip.onclick = (e) => {
    const box = strip.getBoundingClientRect();
    api.pause();
    api.seek(((e.clientX - box.left) / box.width) * api.duration);
  };

  function showDetails(s) {
    details.replaceChildren();
    element('b', { textContent: `Strike ${s.index + 1}` }, details);
    const table = element('table', {}, details);
    for (const [key, name] of kDetailFields) {
      if (!(key in s)) continue;
      const tr = element('tr', {}, table);
      element('td', { textContent: name }, tr);
      element('td', { textContent: formatNumber(s[key], 3) }, tr);
    }
    const close = element('button', { textContent: 'close' }, details);
    close.onclick = () => (details.style.display = 'none');
    details.style.display = 'block';
  }

  const labelPool = [];
  return {
    update(t, playing) {
      const text = `t ${t.toFixed(3)} s`;
      clock.textContent = text;
      timeText.textContent = `${t.toFixed(2)} / ${api.duration.toFixed(2)} s`;
      scrub.value = t;
      play.textContent = playing ? 'Pause' : 'Play';
    },
    setCameraMode(mode) {
      cameraSelect.value = mode;
    },
    // labels: {x, y, text} at their markers on screen; laid out not to overlap.
    drawLabels(labels) {
      const sized = labels.map((l) => ({ ...l, x: l.x + 10, y: l.y - 8, width: 8 + 7 * l.text.length, height: 17 }));
      const placed = layoutLabels(sized);
      placed.forEach((p, i) => {
        const div = labelPool[i] ?? (labelPool[i] = element('div', { className: 'nb-label' }));
        div.textContent = sized[i].text;
        div.style.left = `${p.x}px`;
        div.style.top = `${p.y}px`;
        div.style.display = 'block';
      });
      for (let i = placed.length; i < labelPool.length; ++i) labelPool[i].style.display = 'none';
    },
  };
}
