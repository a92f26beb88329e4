// Header (title, status, partial-run banner) and the model/scenario/log texts as collapsible blocks.
import { esc } from './plots.js';

export function renderHeader(container, data) {
  const st = data.status || {};
  const completed = st.completed !== false;
  const end = Number.isFinite(st.end_time) ? `${+st.end_time.toPrecision(6)} s` : '?';
  container.innerHTML = `<h1>${esc(data.title)}</h1>
    <div class="meta">${completed ? `<span class="ok">Completed</span> to ${esc(end)}` : `<span class="bad">PARTIAL</span> stopped at ${esc(end)}`}
    ${data.generated ? ' · generated ' + esc(data.generated) : ''}${data.version ? ' · hsm ' + esc(data.version) : ''}</div>
    ${completed ? '' : `<div id="partial-banner" class="partial-banner" role="alert"><b>PARTIAL RUN — the simulation did not finish.</b>
      Results end at ${esc(end)}. Failure: <span class="failure">${esc(st.failure || '(no failure text)')}</span></div>`}`;
}

export function renderTexts(container, texts) {
  if (!texts.length) { container.innerHTML = '<p class="muted">No texts in this report.</p>'; return; }
  container.innerHTML = texts.map((t) => `<details class="text-block"><summary>${esc(t.title)}</summary><pre>${esc(t.text)}</pre></details>`).join('');
}
