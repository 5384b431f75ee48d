// The uPlot panels: one joint's commanded and measured angle over the last seconds, F over
// generations, and the champion's fitness parts.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

export const WINDOW_S = 10;

function plotWidth(el) {
  return Math.max(el.clientWidth, 300);
}

export class JointPlot {
  constructor(el, select, names) {
    this.el = el;
    this.names = names;
    this.joint = 0;
    this.t = [];
    this.command = [];
    this.measured = [];
    for (const [i, n] of names.entries()) select.add(new Option(n, String(i)));
    select.addEventListener('change', () => {
      this.joint = Number(select.value);
      this.reset();
    });
    this.plot = new uPlot({
      width: plotWidth(el), height: 200, legend: { live: false },
      scales: { x: { time: false } },
      axes: [{ label: 's' }, { label: 'rad' }],
      series: [{}, { label: 'commanded', stroke: '#d0453a', width: 1.5 },
        { label: 'measured', stroke: '#2f6db3', width: 1.5 }],
    }, [[], [], []], el);
  }

  reset() {
    this.t = []; this.command = []; this.measured = [];
    this.plot.setData([[], [], []]);
  }

  // t in seconds; either value may be null (not known at that instant).
  push(t, command, measured) {
    if (this.t.length && t < this.t[this.t.length - 1]) this.reset();  // time went back: a new trial
    this.t.push(t);
    this.command.push(command);
    this.measured.push(measured);
    while (this.t.length && this.t[0] < t - WINDOW_S) {
      this.t.shift(); this.command.shift(); this.measured.shift();
    }
  }

  // Replaces the data: a replay shows the file's last WINDOW_S seconds up to the cursor.
  setWindow(t, command, measured) {
    this.t = t; this.command = command; this.measured = measured;
  }

  draw() {
    this.plot.setData([this.t, this.command, this.measured]);
  }
}

export class ProgressPlot {
  constructor(el, label) {
    this.label = label;
    this.plot = new uPlot({
      width: plotWidth(el), height: 180, legend: { live: false },
      scales: { x: { time: false } },
      axes: [{ label: 'generation' }, { label: 'F' }],
      series: [{}, { label: 'best', stroke: '#2f6db3', width: 1.5 },
        { label: 'mean', stroke: '#7a8594', width: 1.5 },
        { label: 'best ever', stroke: '#d0453a', width: 1, dash: [4, 4] }],
    }, [[], [], [], []], el);
  }

  show(progress) {
    this.label.textContent = progress.run_id ? `${progress.run_id} (${progress.method})` : '';
    const h = progress.history;
    this.plot.setData([h.map((r) => r.generation), h.map((r) => r.best), h.map((r) => r.mean),
      h.map((r) => r.best_ever)]);
  }
}

// JSON carries a non-finite number as null.
function fixed(v, digits, unit = '') {
  return v === null || v === undefined ? '–' : v.toFixed(digits) + unit;
}

export function showChampion(table, c) {
  const rows = [
    ['run', c.run_id], ['generation', c.generation], ['F', fixed(c.fitness, 4)],
    ['F distance part', fixed(c.fitness_distance, 4)], ['F frequency part', fixed(c.fitness_frequency, 4)],
    ['distance', fixed(c.distance, 3, ' m')],
  ];
  table.tBodies[0].replaceChildren(...rows.map(([k, v]) => {
    const tr = document.createElement('tr');
    const a = document.createElement('td'); a.className = 'label'; a.textContent = k;
    const b = document.createElement('td'); b.textContent = String(v);
    tr.append(a, b);
    return tr;
  }));
}
