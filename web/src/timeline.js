// The timeline under the avatar: words, chunks, gesture phases and both wrists' speed on one time axis,
// with the cursor at the current time. Pure drawing; main.js owns the time.

export const PHASE_COLORS = {
  preparation: '#5b9bd5',
  stroke: '#e8833a',
  hold: '#e3c148',
  retraction: '#8791a3',
};
const WRIST_COLORS = { right: '#ff9f5a', left: '#4fd1e0' };
const GUTTER = 86;

// Row layout in CSS pixels: [label, top, height].
function rows(height) {
  const axis = 16;
  const words = 24, chunks = 18, gestures = 22;
  const speed = Math.max(40, height - axis - words - chunks - gestures - 18);
  let y = axis;
  const out = {};
  for (const [name, h] of [['words', words], ['chunks', chunks], ['gestures', gestures], ['speed', speed]]) {
    out[name] = { top: y + 3, height: h - 3 };
    y += h + (name === 'gestures' ? 6 : 0);
  }
  return out;
}

export class Timeline {
  constructor(canvas, data, duration) {
    this.canvas = canvas;
    this.data = data || {};
    this.duration = Math.max(duration, 1e-3);
    this.speed = null; // { fps, right: [], left: [] }
  }

  setWristSpeed(speed) {
    this.speed = speed;
  }

  // The time under a horizontal CSS-pixel position.
  timeAt(x) {
    const w = this.canvas.clientWidth - GUTTER - 10;
    return Math.min(this.duration, Math.max(0, ((x - GUTTER) / w) * this.duration));
  }

  x(t) {
    const w = this.canvas.clientWidth - GUTTER - 10;
    return GUTTER + (t / this.duration) * w;
  }

  draw(t) {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const W = c.clientWidth, H = c.clientHeight;
    if (c.width !== Math.round(W * dpr) || c.height !== Math.round(H * dpr)) {
      c.width = Math.round(W * dpr);
      c.height = Math.round(H * dpr);
    }
    const g = c.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, W, H);
    g.font = '11px system-ui, sans-serif';
    g.textBaseline = 'middle';
    const r = rows(H);

    // Time axis.
    g.fillStyle = '#7d8796';
    g.strokeStyle = '#3a404b';
    const step = this.duration > 12 ? 2 : this.duration > 5 ? 1 : 0.5;
    for (let s = 0; s <= this.duration + 1e-9; s += step) {
      const x = this.x(s);
      g.beginPath();
      g.moveTo(x, 12);
      g.lineTo(x, H);
      g.stroke();
      g.fillText(`${Number(s.toFixed(1))} s`, x + 3, 7);
    }

    const label = (text, row) => {
      g.fillStyle = '#9aa4b4';
      g.fillText(text, 8, row.top + row.height / 2);
    };
    const box = (a, b, row, fill, text, textColor) => {
      const x0 = this.x(a), x1 = this.x(b);
      g.fillStyle = fill;
      g.fillRect(x0, row.top, Math.max(1, x1 - x0), row.height);
      if (text && x1 - x0 > 14) {
        g.save();
        g.beginPath();
        g.rect(x0, row.top, x1 - x0, row.height);
        g.clip();
        g.fillStyle = textColor || '#101318';
        g.fillText(text, x0 + 3, row.top + row.height / 2);
        g.restore();
      }
    };

    label('words', r.words);
    for (const w of this.data.words || []) {
      box(w.start, w.end, r.words, (w.chunk ?? 0) % 2 ? '#b9c7dc' : '#d9e2ee', w.text);
    }
    label('chunks', r.chunks);
    for (const ch of this.data.chunks || []) {
      if (!ch.speech) continue;
      box(ch.speech.start, ch.speech.end, r.chunks, ch.index % 2 ? '#556683' : '#66789a', `chunk ${ch.index}`, '#e8ecf2');
      if (typeof ch.nucleus === 'number') {
        const x = this.x(ch.nucleus);
        g.fillStyle = '#ffd36b';
        g.beginPath();
        g.moveTo(x, r.chunks.top);
        g.lineTo(x + 4, r.chunks.top + r.chunks.height / 2);
        g.lineTo(x, r.chunks.top + r.chunks.height);
        g.lineTo(x - 4, r.chunks.top + r.chunks.height / 2);
        g.fill();
      }
    }
    label('gestures', r.gestures);
    for (const ge of this.data.gestures || []) {
      for (const p of ge.phases || []) {
        box(p.start, p.end, r.gestures, PHASE_COLORS[p.type] || '#777', p.type === 'stroke' ? ge.id : p.type);
      }
    }

    // Wrist speed: both wrists on one scale.
    label('wrist m/s', r.speed);
    const sp = this.speed;
    if (sp && sp.fps > 0) {
      let max = 0.2;
      for (const side of ['right', 'left']) for (const v of sp[side] || []) if (v > max) max = v;
      max = Math.ceil(max * 5) / 5;
      const y = (v) => r.speed.top + r.speed.height * (1 - v / max);
      g.fillStyle = '#6f7a8a';
      g.fillText(`${max.toFixed(1)}`, GUTTER - 24, r.speed.top + 5);
      g.fillText('0', GUTTER - 24, r.speed.top + r.speed.height - 4);
      let legend = GUTTER + 6;
      for (const side of ['right', 'left']) {
        const vs = sp[side] || [];
        g.strokeStyle = WRIST_COLORS[side];
        g.lineWidth = 1.5;
        g.setLineDash(side === 'left' ? [5, 3] : []); // the wrists of a symmetric gesture overlap
        g.beginPath();
        vs.forEach((v, i) => {
          const x = this.x(i / sp.fps);
          if (i === 0) g.moveTo(x, y(v));
          else g.lineTo(x, y(v));
        });
        g.stroke();
        g.setLineDash([]);
        g.fillStyle = WRIST_COLORS[side];
        g.fillText(`${side} wrist`, legend, r.speed.top + 6);
        legend += 78;
      }
      g.lineWidth = 1;
    }

    // The cursor.
    const x = this.x(t);
    g.strokeStyle = '#ffffff';
    g.lineWidth = 1.5;
    g.beginPath();
    g.moveTo(x, 12);
    g.lineTo(x, H);
    g.stroke();
    g.lineWidth = 1;
  }
}
