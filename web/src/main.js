// The evogait dashboard: experiments, one experiment, one evaluation (with a 3D replay), workers.
// Hash routes: #/, #/experiments/ID, #/evaluations/ID[?vs=ID2], #/workers.
import { api, ApiError, onReachability } from './api.js';
import { linePlot, scatterPlot, parallelPlot } from './plot.js';

const app = document.getElementById('app');
let timers = [];
let disposers = [];

function clearPage() {
  timers.forEach(clearInterval);
  timers = [];
  disposers.forEach((d) => d());
  disposers = [];
  app.innerHTML = '';
}

function every(ms, f) {
  f();
  timers.push(setInterval(f, ms));
}

function h(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (v !== undefined && v !== null && v !== false) e.setAttribute(k, v);
  }
  for (const c of children.flat()) e.append(c instanceof Node ? c : document.createTextNode(c ?? ''));
  return e;
}

const num = (v, digits = 3) => (v === null || v === undefined || Number.isNaN(v) ? '–' : (+v).toFixed(digits));
const duration = (s) => {
  if (s === null || s === undefined || !Number.isFinite(s)) return '–';
  if (s < 60) return `${Math.round(s)} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${Math.round(s % 60)} s`;
  return `${Math.floor(s / 3600)} h ${Math.round((s % 3600) / 60)} min`;
};

function showError(where, err) {
  where.replaceChildren(h('p', { class: 'error', role: 'alert' }, err.message || String(err)));
}

// An indicator's name as a label with its unit: "speed_mps" -> "speed (m/s)".
const SUFFIXES = [['_mps', 'm/s'], ['_hz', 'Hz'], ['_deg', 'deg'], ['_per_rad', '1/rad'], ['_rad', 'rad'], ['_j', 'J'], ['_m', 'm'], ['_s', 's']];
const label = (name) => {
  for (const [suffix, unit] of SUFFIXES) {
    if (name.endsWith(suffix)) return `${name.slice(0, -suffix.length).replace(/_/g, ' ')} (${unit})`;
  }
  return name.replace(/_/g, ' ');
};
// The genes, the indicators and the options, as the gateway declares them (GET /api/v1/schema):
// the dashboard keeps no copy. Asked once, when first needed.
let schemaRequest = null;
const schema = () => {
  if (!schemaRequest) schemaRequest = api.get('/schema').catch((e) => { schemaRequest = null; throw e; });
  return schemaRequest;
};
const unitOf = (name) => (SUFFIXES.find(([suffix]) => name.endsWith(suffix)) || [null, ''])[1];
// [[name, unit]] of the genes, in Table I order.
const genesOf = (s) => s.genes.map((g) => [g.name, unitOf(g.name)]);
const enumOf = (s, ...path) => path.reduce((o, k) => o.properties[k], s.schemas.ExperimentConfig).enum;

// ---------------------------------------------------------------------------------- experiments

function experimentForm(s, onSubmitted) {
  const fields = [
    ['name', 'Name', h('input', { name: 'name', value: 'dashboard' })],
    ['algorithm', 'Algorithm', h('select', { name: 'algorithm' }, ...enumOf(s, 'algorithm').map((a) => h('option', { value: a }, a)))],
    ['population_size', 'Population', h('input', { name: 'population_size', type: 'number', value: '8' })],
    ['generations', 'Generations', h('input', { name: 'generations', type: 'number', value: '3' })],
    ['seed', 'Seed', h('input', { name: 'seed', type: 'number', value: '1' })],
    ['trial.duration_s', 'Trial duration (s)', h('input', { name: 'trial.duration_s', type: 'number', step: 'any', value: '3' })],
    ['fitness.preset', 'Fitness', h('select', { name: 'fitness.preset' }, ...enumOf(s, 'fitness', 'preset').map((a) => h('option', { value: a }, a)))],
    ['extra', 'More (JSON)', h('textarea', { name: 'extra', placeholder: '{"robust": {"conditions": 4}}' })],
  ];
  const rows = new Map();
  const general = h('p', { class: 'error', role: 'alert' });
  const form = h('form', { id: 'submit-form', novalidate: true },
    ...fields.map(([key, text, input]) => {
      const err = h('div', { class: 'error', 'data-error-for': key });
      const row = h('div', { class: 'field', 'data-field': key }, h('label', {}, text), input, err);
      rows.set(key, { row, err });
      return row;
    }),
    general,
    h('button', { class: 'primary', type: 'submit' }, 'Submit experiment'));
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    for (const { row, err } of rows.values()) {
      row.classList.remove('invalid');
      err.textContent = '';
    }
    general.textContent = '';
    const v = (n) => form.elements[n].value;
    let body;
    try {
      body = JSON.parse(v('extra').trim() || '{}');
    } catch (x) {
      rows.get('extra').row.classList.add('invalid');
      rows.get('extra').err.textContent = `not JSON: ${x.message}`;
      return;
    }
    const number = (s) => (s.trim() === '' ? s : Number(s));
    Object.assign(body, {
      name: v('name'), algorithm: v('algorithm'), population_size: number(v('population_size')),
      generations: number(v('generations')), seed: number(v('seed')),
    });
    body.trial = { ...(body.trial || {}), duration_s: number(v('trial.duration_s')) };
    body.fitness = { ...(body.fitness || {}), preset: v('fitness.preset') };
    try {
      const r = await api.post('/experiments', body);
      onSubmitted(r.id);
    } catch (x) {
      // The API names the field first ("population_size: must be ..."): show it there.
      const m = /^([A-Za-z_][\w.[\]]*):/.exec(x.message);
      const path = m ? m[1] : '';
      const keys = [...rows.keys()];
      const key = keys.find((k) => path === k || path.startsWith(`${k}.`) || path.startsWith(`${k}[`)) ||
        keys.find((k) => k.includes('.') && path.split('.')[0] === k.split('.')[0] && path === k) ||
        (m ? 'extra' : null);
      if (key) {
        rows.get(key).row.classList.add('invalid');
        rows.get(key).err.textContent = x.message;
      } else {
        general.textContent = x.message;
      }
    }
  });
  return form;
}

async function experimentsPage() {
  const table = h('tbody');
  const status = h('p', { class: 'muted' });
  const formBody = h('div', {}, h('p', { class: 'muted' }, 'Loading…'));
  const formPanel = h('div', { class: 'panel' }, h('h2', {}, 'New experiment'), formBody);
  app.append(
    h('h1', {}, 'Experiments'),
    h('div', { class: 'grid-form' },
      h('div', { class: 'panel scroll' },
        h('table', { id: 'experiments' },
          h('thead', {}, h('tr', {}, ...['Id', 'Name', 'Algorithm', 'Status', 'Progress', 'Eval/s', 'ETA', 'Best fitness', 'Best speed (m/s)', ''].map((t) => h('th', {}, t)))),
          table),
        status),
      formPanel));
  // The form is built from the gateway's schema (the algorithms and presets it offers).
  function buildForm() {
    schema().then((s) => formPanel.replaceChildren(h('h2', {}, 'New experiment'), experimentForm(s, (id) => { location.hash = `#/experiments/${id}`; })))
      .catch((e) => { showError(formBody, e); setTimeout(() => { if (formPanel.isConnected) buildForm(); }, 2000); });
  }
  buildForm();
  const best = new Map();
  every(2000, async () => {
    try {
      const list = await api.get('/experiments?limit=50');
      const details = await Promise.all(list.experiments.map((e) => (e.status === 'running' || e.status === 'queued' ? api.get(`/experiments/${e.id}`) : null)));
      await Promise.all(list.experiments.map(async (e) => {
        if ((!best.has(e.id) || e.status === 'running') && e.evaluations_done > 0) {
          try {
            best.set(e.id, await api.get(`/experiments/${e.id}/best`));
          } catch { /* none yet */ }
        }
      }));
      table.replaceChildren(...list.experiments.map((e, i) => {
        const d = details[i];
        const p = d ? d.progress : null;
        const frac = e.evaluations_total ? e.evaluations_done / e.evaluations_total : 0;
        const b = best.get(e.id);
        const actions = h('td', {});
        const act = async (f) => {
          try {
            await f();
          } catch (x) {
            status.textContent = x.message;
          }
        };
        if (e.status === 'running' || e.status === 'queued') actions.append(h('button', { onclick: (ev) => { ev.stopPropagation(); act(() => api.post(`/experiments/${e.id}/cancel`)); } }, 'Cancel'));
        if (e.status === 'failed' || e.status === 'cancelled') actions.append(h('button', { onclick: (ev) => { ev.stopPropagation(); act(() => api.post(`/experiments/${e.id}/resume`)); } }, 'Resume'));
        if (e.status !== 'running' && e.status !== 'queued') {
          actions.append(' ', h('button', { class: 'danger', onclick: (ev) => {
            ev.stopPropagation();
            if (confirm(`Delete experiment ${e.id} and all its evaluations?`)) act(() => api.del(`/experiments/${e.id}`));
          } }, 'Delete'));
        }
        return h('tr', { class: 'clickable', 'data-id': e.id, onclick: () => { location.hash = `#/experiments/${e.id}`; } },
          h('td', { class: 'num' }, e.id), h('td', {}, e.name), h('td', {}, e.algorithm),
          h('td', {}, h('span', { class: `badge ${e.status}` }, e.status)),
          h('td', {}, h('span', { class: 'progress', role: 'progressbar', 'aria-valuenow': Math.round(frac * 100) }, h('div', { style: `width:${(frac * 100).toFixed(1)}%` })), ` ${e.evaluations_done}/${e.evaluations_total}`),
          h('td', { class: 'num' }, p ? num(p.evaluations_per_s, 2) : '–'),
          h('td', { class: 'num' }, p ? duration(p.eta_s) : '–'),
          h('td', { class: 'num' }, num(e.best_fitness, 4)),
          h('td', { class: 'num' }, b ? num(b.indicators.speed_mps, 3) : '–'),
          actions);
      }));
      status.textContent = `${list.total} experiments`;
    } catch (x) {
      status.textContent = x.message;
    }
  });
}

// ---------------------------------------------------------------------------------- one experiment

function evaluationsGrid(id) {
  const state = { sort: 'fitness', desc: true, offset: 0, limit: 20, fell: '' };
  const body = h('tbody');
  const info = h('span', { class: 'muted' });
  const columns = [['id', 'Id'], ['generation', 'Gen'], ['individual', 'Ind'], ['fitness', 'Fitness'], ['speed_mps', 'Speed (m/s)'], ['lateral_deviation_m', 'Lateral (m)'], ['foot_slip_mps', 'Slip (m/s)'], ['step_frequency_hz', 'Steps (Hz)'], ['cost_of_transport', 'CoT'], ['fell', 'Fell']];
  const head = h('tr', {}, ...columns.map(([key, text]) => h('th', { class: key === 'fell' ? '' : 'sortable num', onclick: () => {
    if (key === 'fell') return;
    state.desc = state.sort === key ? !state.desc : true;
    state.sort = key;
    state.offset = 0;
    load();
  } }, text)));
  const fell = h('select', { onchange: (e) => { state.fell = e.target.value; state.offset = 0; load(); } }, h('option', { value: '' }, 'all'), h('option', { value: 'false' }, 'walked'), h('option', { value: 'true' }, 'fell'));
  async function load() {
    const q = new URLSearchParams({ sort: state.sort, order: state.desc ? 'desc' : 'asc', limit: state.limit, offset: state.offset });
    if (state.fell) q.set('fell', state.fell);
    try {
      const r = await api.get(`/experiments/${id}/evaluations?${q}`);
      body.replaceChildren(...r.evaluations.map((e) => h('tr', { class: 'clickable', onclick: () => { location.hash = `#/evaluations/${e.id}`; } },
        ...columns.map(([key]) => {
          const v = key in e ? e[key] : e.indicators[key];
          return h('td', { class: key === 'fell' ? '' : 'num' }, typeof v === 'boolean' ? (v ? 'yes' : 'no') : Number.isInteger(v) ? String(v) : num(v, 4));
        }))));
      info.textContent = `${r.total === 0 ? 0 : state.offset + 1}–${state.offset + r.evaluations.length} of ${r.total}`;
      state.total = r.total;
    } catch (x) {
      info.textContent = x.message;
    }
  }
  load();
  return {
    reload: load,
    element: h('div', { class: 'panel' },
      h('h2', {}, 'Evaluations'),
      h('div', { class: 'controls' }, 'Show ', fell, h('a', { class: 'button', href: `/api/v1/experiments/${id}/evaluations?format=csv&limit=10000`, download: `experiment-${id}.csv`, id: 'csv' }, 'Download CSV')),
      h('table', { id: 'evaluations' }, h('thead', {}, head), body),
      h('div', { class: 'pager' },
        h('button', { onclick: () => { state.offset = Math.max(0, state.offset - state.limit); load(); } }, '‹ Previous'),
        h('button', { onclick: () => { if (state.offset + state.limit < (state.total || 0)) { state.offset += state.limit; load(); } } }, 'Next ›'),
        info)),
  };
}

async function experimentPage(id) {
  const title = h('h1', {}, `Experiment ${id}`);
  const summary = h('div', { class: 'kv' });
  const bestCard = h('div', {});
  const fitnessPlot = h('div', { id: 'fitness-plot' });
  const scatter = h('div', { id: 'scatter' });
  const parallel = h('div', { id: 'parallel' });
  const declared = await schema();
  const GENES = genesOf(declared);
  // The feedback model's gains are shown for experiments that search them only.
  const FEEDBACK = new Set(declared.genes.filter((g) => g.model === 'cpg-feedback').map((g) => g.name));
  const searched = () => GENES.filter(([g]) => !FEEDBACK.has(g) || (experiment && experiment.config && experiment.config.gait_model === 'cpg-feedback'));
  // Every real-valued indicator can be plotted (the flags and counts cannot).
  const choices = declared.indicators.filter((i) => i.kind === 'real').map((i) => i.name);
  const xSel = h('select', { id: 'scatter-x' }, ...choices.map((c) => h('option', { value: c }, c)));
  const ySel = h('select', { id: 'scatter-y' }, ...choices.map((c) => h('option', { value: c }, c)));
  xSel.value = 'speed_mps';  // the default view: speed against lateral deviation
  ySel.value = 'lateral_deviation_m';
  const grid = evaluationsGrid(id);
  app.append(title,
    h('div', { class: 'grid3' },
      h('div', { class: 'panel' }, h('h2', {}, 'Fitness per generation'), fitnessPlot),
      h('div', { class: 'panel' }, h('h2', {}, 'Progress'), summary, h('h2', { style: 'margin-top:14px' }, 'Best gait'), bestCard)),
    h('div', { class: 'panel' }, h('h2', {}, 'Every evaluation'), h('div', { class: 'controls' }, 'x ', xSel, ' y ', ySel, h('span', { class: 'muted' }, 'colour: fitness; click a point to open it')), scatter),
    h('div', { class: 'panel' }, h('h2', {}, 'Genes (parallel coordinates)'), parallel),
    grid.element);
  let experiment = null;
  let lastDone = null;
  async function drawScatter() {
    const genes = searched();
    const fields = [...new Set([xSel.value, ySel.value, 'fitness', ...genes.map((g) => g[0])])];
    const s = await api.get(`/experiments/${id}/series?fields=${fields.join(',')}&max_points=2000`);
    const c = s.columns;
    let front = null;
    if (experiment && experiment.algorithm === 'nsga2') {
      const p = await api.get(`/experiments/${id}/pareto`);
      if (p.front) {
        // A member gives its objectives; an axis that is not one is read from its evaluation.
        const row = new Map(s.ids.map((eid, i) => [eid, i]));
        const value = (m, k) => (k in m.objectives ? m.objectives[k] : row.has(m.evaluation_id) ? c[k][row.get(m.evaluation_id)] : NaN);
        front = p.front.members.map((m) => [value(m, xSel.value), value(m, ySel.value)]);
      }
    }
    scatterPlot(scatter, {
      width: 1300, height: 380,
      points: s.ids.map((eid, i) => ({ id: eid, x: c[xSel.value][i], y: c[ySel.value][i], c: c.fitness[i] })),
      xlabel: label(xSel.value), ylabel: label(ySel.value), clabel: 'fitness', front,
      onClick: (eid) => { location.hash = `#/evaluations/${eid}`; },
    });
    parallelPlot(parallel, {
      rows: s.ids.map((_, i) => ({ values: genes.map(([g]) => c[g][i]), c: c.fitness[i] })),
      dims: genes.map(([g, u]) => ({ name: g.replace(/_(per_rad|deg|rad|hz|s)$/, ''), unit: u })),
      clabel: 'fitness',
    });
    if (s.total > s.count) scatter.append(h('p', { class: 'muted' }, `${s.count} of ${s.total} evaluations shown (every ${s.step}th, and the best)`));
  }
  xSel.onchange = ySel.onchange = drawScatter;
  every(1000, async () => {
    try {
      experiment = await api.get(`/experiments/${id}`);
      const p = experiment.progress;
      title.textContent = `Experiment ${id}: ${experiment.name}`;
      summary.replaceChildren(
        h('div', {}, 'Status'), h('div', {}, h('span', { class: `badge ${experiment.status}` }, experiment.status)),
        h('div', {}, 'Algorithm'), h('div', {}, experiment.algorithm),
        h('div', {}, 'Evaluations'), h('div', {}, h('span', { class: 'progress', role: 'progressbar' }, h('div', { style: `width:${(100 * p.evaluations_done / Math.max(1, p.evaluations_total)).toFixed(1)}%` })), ` ${p.evaluations_done} / ${p.evaluations_total}`),
        h('div', {}, 'Generation'), h('div', {}, `${p.generation ?? 0} / ${p.generations}`),
        h('div', {}, 'Rate'), h('div', {}, `${num(p.evaluations_per_s, 2)} evaluations/s`),
        h('div', {}, 'ETA'), h('div', {}, duration(p.eta_s)));
      // The last generation's statistics and front are stored after its evaluations: redraw
      // when the status changes too.
      const done = `${p.evaluations_done} ${experiment.status}`;
      if (done === lastDone) return;
      const first = lastDone === null;
      lastDone = done;
      const has = p.evaluations_done > 0;
      const [gens, b] = await Promise.all([api.get(`/experiments/${id}/generations`), has ? api.get(`/experiments/${id}/best`) : null,
        has ? drawScatter() : null, has && !first ? grid.reload() : null]);
      const pts = (k) => gens.generations.map((g) => [g.generation, g[k]]);
      linePlot(fitnessPlot, {
        series: [
          { name: 'best', colour: '#2563eb', points: pts('best_fitness') },
          { name: 'mean', colour: '#16a34a', points: pts('mean_fitness') },
          { name: 'worst', colour: '#dc2626', points: pts('worst_fitness'), dash: '4 3' },
        ],
        xlabel: 'generation', ylabel: 'fitness',
      });
      if (b) {
        bestCard.replaceChildren(h('div', { class: 'kv' },
          h('div', {}, 'Evaluation'), h('div', {}, h('a', { href: `#/evaluations/${b.id}`, id: 'best-link' }, `${b.id} (generation ${b.generation})`)),
          h('div', {}, 'Fitness'), h('div', {}, num(b.fitness, 4)),
          h('div', {}, 'Speed'), h('div', {}, `${num(b.indicators.speed_mps)} m/s`),
          h('div', {}, 'Fell'), h('div', {}, b.indicators.fell ? `yes, at ${num(b.indicators.fall_time_s, 2)} s` : 'no'),
          h('div', {}, 'Lateral deviation'), h('div', {}, `${num(b.indicators.lateral_deviation_m)} m`),
          h('div', {}, 'Foot slip'), h('div', {}, `${num(b.indicators.foot_slip_mps)} m/s`),
          h('div', {}, 'Steps'), h('div', {}, `${num(b.indicators.step_frequency_hz, 2)} Hz`)));
      }
    } catch (x) {
      showError(summary, x);
    }
  });
}

// ---------------------------------------------------------------------------------- one evaluation

let robotModel = null;

async function evaluationPage(id, vs) {
  const title = h('h1', {}, `Evaluation ${id}`);
  const replayBox = h('div', { id: 'replay' }, h('p', { class: 'muted' }, 'Re-simulating the trial on a worker…'));
  const controls = h('div', { class: 'controls' });
  const indicators = h('div', { class: 'kv' });
  const genome = h('div', { class: 'kv' });
  const joints = h('div', { id: 'joint-plot' });
  const compare = h('div', {});
  const GENES = genesOf(await schema());
  app.append(title,
    h('div', { class: 'grid3' },
      h('div', { class: 'panel' }, h('h2', {}, '3D replay'), replayBox, controls),
      h('div', { class: 'panel' }, h('h2', {}, 'Indicators'), indicators, h('h2', { style: 'margin-top:14px' }, 'Genome'), genome,
        h('h2', { style: 'margin-top:14px' }, 'Downloads'),
        h('div', { class: 'controls' },
          h('a', { class: 'button', href: `/api/v1/evaluations/${id}`, download: `evaluation-${id}.json` }, 'Evaluation JSON'),
          h('a', { class: 'button', href: `/api/v1/evaluations/${id}/trajectory`, download: `trajectory-${id}.json` }, 'Trajectory'),
          h('a', { class: 'button', href: `/api/v1/evaluations/${id}/export` }, 'NAOqi export')))),
    h('div', { class: 'panel' }, h('h2', {}, 'Joint angles: target (dashed) and measured'), joints),
    compare);
  try {
    const e = await api.get(`/evaluations/${id}`);
    title.textContent = `Evaluation ${id} (experiment ${e.experiment_id}, generation ${e.generation}, individual ${e.individual})`;
    title.prepend(h('a', { href: `#/experiments/${e.experiment_id}` }, '‹ '), '');
    indicators.replaceChildren(
      ...Object.entries({ fitness: e.fitness, ...e.indicators }).flatMap(([k, v]) => [h('div', {}, label(k)), h('div', {}, typeof v === 'boolean' ? (v ? 'yes' : 'no') : Number.isInteger(v) ? String(v) : num(v, 4))]));
    // An open-loop genome's JSON has Table I's genes only; a feedback genome's has its gains too.
    genome.replaceChildren(...GENES.filter(([g]) => g in e.genome).flatMap(([g, u]) => [h('div', {}, g), h('div', {}, `${num(e.genome[g], 3)} ${u}`)]));
    if (e.crosschecks && e.crosschecks.length) {
      const c = e.crosschecks[e.crosschecks.length - 1];
      compare.append(h('div', { class: 'panel' }, h('h2', {}, 'Bullet against MuJoCo'),
        h('table', {}, h('thead', {}, h('tr', {}, h('th', {}, 'indicator'), h('th', { class: 'num' }, 'Bullet'), h('th', { class: 'num' }, 'MuJoCo'))),
          h('tbody', {}, ...['speed_mps', 'fell', 'fall_time_s', 'lateral_deviation_m', 'foot_slip_mps', 'step_frequency_hz'].map((k) =>
            h('tr', {}, h('td', {}, label(k)), h('td', { class: 'num' }, String(c.bullet[k] ?? '–')), h('td', { class: 'num' }, String(c.mujoco[k] ?? '–'))))))));
    }
  } catch (x) {
    showError(indicators, x);
    return;
  }
  const otherId = vs;
  if (!otherId) {
    compare.append(h('div', { class: 'panel controls' }, 'Compare with evaluation ',
      h('input', { id: 'vs', type: 'number', style: 'width:120px' }),
      h('button', { onclick: () => { const v = document.getElementById('vs').value; if (v) location.hash = `#/evaluations/${id}?vs=${v}`; } }, 'Compare')));
  } else {
    try {
      const [a, b] = await Promise.all([api.get(`/evaluations/${id}`), api.get(`/evaluations/${otherId}`)]);
      compare.append(h('div', { class: 'panel' }, h('h2', {}, `Side by side: ${id} and ${otherId}`),
        h('table', {}, h('thead', {}, h('tr', {}, h('th', {}, 'indicator'), h('th', { class: 'num' }, `#${id}`), h('th', { class: 'num' }, `#${otherId}`))),
          h('tbody', {}, ...[['fitness', a.fitness, b.fitness], ...Object.keys(a.indicators).map((k) => [k, a.indicators[k], b.indicators[k]])].map(([k, x, y]) =>
            h('tr', {}, h('td', {}, label(k)), h('td', { class: 'num' }, typeof x === 'number' ? num(x, 4) : String(x)), h('td', { class: 'num' }, typeof y === 'number' ? num(y, 4) : String(y))))))));
    } catch (x) {
      compare.append(h('p', { class: 'error' }, x.message));
    }
  }
  try {
    robotModel = robotModel || (await api.get('/robot'));
    const data = await api.get(`/evaluations/${id}/trajectory`);
    replayBox.replaceChildren();
    const time = h('span', { id: 'replay-time', class: 'muted' });
    const scrub = h('input', { type: 'range', min: 0, max: 1000, value: 0, id: 'scrub', style: 'flex:1' });
    const { Replay } = await import('./replay.js');  // three.js only where a replay is shown
    const replay = new Replay(replayBox, robotModel, data, {
      onFrame: (i, f) => {
        time.textContent = `t = ${f.t_s.toFixed(2)} s`;
        if (!scrub.matches(':active')) scrub.value = Math.round((1000 * i) / Math.max(1, data.trajectory.frames.length - 1));
      },
    });
    disposers.push(() => replay.dispose());
    window.evogaitReplay = replay;
    const play = h('button', { id: 'play', onclick: () => { replay.playing = !replay.playing; play.textContent = replay.playing ? 'Pause' : 'Play'; } }, 'Pause');
    scrub.addEventListener('input', () => { replay.playing = false; play.textContent = 'Play'; replay.seek((scrub.value / 1000) * replay.duration); });
    const speed = h('select', { id: 'speed', onchange: (ev) => { replay.speed = Number(ev.target.value); } }, ...[0.25, 0.5, 1, 2, 4].map((s) => h('option', { value: s, selected: s === 1 }, `${s}×`)));
    controls.replaceChildren(play, scrub, speed, time,
      h('span', { class: 'muted' }, data.matches_stored ? 'indicators match the stored ones' : data.robust ? 'nominal trial of a robust evaluation' : 'indicators differ from the stored ones'));
    const t = data.trajectory;
    const names = t.joint_names;
    const pick = ['LHipPitch', 'LKneePitch', 'LAnklePitch', 'LHipRoll'].filter((n) => names.includes(n));
    const colours = ['#2563eb', '#16a34a', '#dc2626', '#9333ea'];
    linePlot(joints, {
      series: pick.flatMap((n, k) => {
        const j = names.indexOf(n);
        return [
          { name: `${n} measured`, colour: colours[k], points: t.frames.map((f) => [f.t_s, f.joint_angles_rad[j]]) },
          { name: `${n} target`, colour: colours[k], dash: '4 3', points: t.frames.map((f, i) => [f.t_s, t.targets_rad[i][j]]) },
        ];
      }),
      xlabel: 'time (s)', ylabel: 'joint angle (rad)', width: 1200, height: 300,
    });
  } catch (x) {
    showError(replayBox, x);
  }
}

// ---------------------------------------------------------------------------------- workers

async function workersPage() {
  const body = h('tbody');
  const info = h('p', { class: 'muted' });
  app.append(h('h1', {}, 'Simulator workers'), h('div', { class: 'panel' },
    h('table', { id: 'workers' }, h('thead', {}, h('tr', {}, ...['Worker', 'Host', 'Capacity', 'Busy', 'Completed', 'Rate (eval/s)', 'Last seen'].map((t) => h('th', {}, t)))), body), info));
  every(2000, async () => {
    try {
      const w = await api.get('/workers');
      body.replaceChildren(...w.workers.map((x) => h('tr', {}, h('td', {}, x.worker_id), h('td', {}, x.host), h('td', { class: 'num' }, x.capacity), h('td', { class: 'num' }, x.busy), h('td', { class: 'num' }, x.completed), h('td', { class: 'num' }, num(x.evaluations_per_s, 2)), h('td', { class: 'num' }, `${num(x.last_seen_s_ago, 1)} s ago`))));
      info.textContent = `${w.workers.length} workers, ${w.capacity} trials at once`;
    } catch (x) {
      info.textContent = x.message;
    }
  });
}

// ---------------------------------------------------------------------------------- routing

function route() {
  clearPage();
  const hash = location.hash.replace(/^#/, '') || '/';
  const [path, query] = hash.split('?');
  const params = new URLSearchParams(query || '');
  let m;
  document.querySelectorAll('nav a[data-nav]').forEach((a) => a.classList.toggle('active', (a.dataset.nav === 'workers') === (path === '/workers')));
  let page;
  if ((m = /^\/experiments\/(\d+)$/.exec(path))) page = experimentPage(Number(m[1]));
  else if ((m = /^\/evaluations\/(\d+)$/.exec(path))) page = evaluationPage(Number(m[1]), params.get('vs'));
  else if (path === '/workers') page = workersPage();
  else page = experimentsPage();
  page.catch((e) => showError(app, e));  // e.g. the schema could not be read
}

const apiStatus = document.getElementById('api-status');
onReachability((ok) => { apiStatus.hidden = ok; });
const token = document.getElementById('token');
token.value = localStorage.getItem('evogait.token') || '';
token.addEventListener('change', () => localStorage.setItem('evogait.token', token.value));
window.addEventListener('hashchange', route);
window.addEventListener('error', (e) => console.error(e.message));
route();
export { ApiError };
