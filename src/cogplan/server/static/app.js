/* cogplan's live page: joins a session (or starts one), draws its behaviour tree with py_trees_js as
   it ticks, shows the camera, the plan, the trace and the account, sends commands, and reconnects
   after a dropped connection. The run belongs to the server: closing the page does not stop it. */

// py_trees-0.6.js refers to these by name (its canvas and timeline code), so they are globals.
var canvas_graph = null;
var canvas_paper = null;
var timeline_graph = null;
var timeline_paper = null;

(function () {
  "use strict";

  const RECONNECT_FIRST_S = 0.5;
  const RECONNECT_MAX_S = 5;
  const TRACE_LIMIT = 1000;           // the oldest lines go first
  const TREES_PER_FRAME = 40;         // snapshots drawn per animation frame at most; the newest always
  const QUEUED_TREES_LIMIT = 500;
  const REFUSED_NOTE_MS = 4000;       // how long "the session is busy" stays before the run's own status
  const STREAM_GRACE_MS = 1500;       // how long a command's answer waits for the stream to show its end
  const NO_CAMERA = "The symbolic backend has no camera: it changes facts, not a simulated room.";

  const params = new URLSearchParams(location.search);
  const token = params.get("token");
  const $ = (id) => document.getElementById(id);

  // What the page has drawn, kept where it draws it: for a person at the console and for the browser tests.
  const view = window.cogplanView = {
    session: null,
    connection: "connecting",
    hellos: 0,
    helloRunning: null,      // whether the session was running at the last hello
    trees: 0,                // tree snapshots drawn on the canvas
    nodeStatuses: {},        // node name -> the statuses it was drawn in, in the order first drawn
    statusPairs: [],         // distinct [node name, status] pairs drawn
    frames: 0,               // camera frames shown (counted when the image has loaded)
    distinctFrames: 0,
    planSteps: 0,
    currentStep: null,
    currentSteps: [],        // distinct steps drawn as the current one
    doneSteps: 0,
    traceLines: 0,
    runs: 0,                 // runs whose end (result and account) the page has shown
    result: null,
    account: null,
    busy: false,
    busyText: "",
  };

  let sessionId = params.get("session");
  // The protocol's words (cogplan.events), sent by the server in every hello: the kinds of event, the
  // statuses of a step and the messages of the feed. Only "hello" itself is known before the first one.
  let K = {}, S = {}, M = { hello: "hello" };

  // ---------------------------------------------------------------- HTTP and the stream

  function api(method, path, body) {
    const headers = { Accept: "application/json" };
    if (token) headers.Authorization = "Bearer " + token;
    if (body !== undefined) headers["Content-Type"] = "application/json";
    return fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  }

  async function readJson(response) {
    try {
      return await response.json();
    } catch (error) {
      return null;
    }
  }

  function errorText(body, response) {
    const error = body && body.error;
    if (error && error.message) return error.message;
    return "the server answered " + response.status + " " + response.statusText;
  }

  function streamUrl() {
    const url = new URL("api/sessions/" + encodeURIComponent(sessionId) + "/stream", location.href);
    url.protocol = location.protocol === "https:" ? "wss:" : "ws:";
    url.search = token ? "?token=" + encodeURIComponent(token) : "";
    url.hash = "";
    return url.toString();
  }

  let reconnectDelay = RECONNECT_FIRST_S;

  function connect() {
    const socket = new WebSocket(streamUrl());
    let opened = false;
    socket.onopen = () => { opened = true; };
    socket.onmessage = (message) => {
      let data;
      try {
        data = JSON.parse(message.data);
      } catch (error) {
        console.warn("cogplan: a message that is not JSON", message.data);
        return;
      }
      handle(data);
    };
    socket.onclose = (closed) => reconnectAfter(opened, closed.code);
  }

  async function reconnectAfter(opened, code) {
    // A refused handshake (a closed session, a wrong token) reaches a browser as code 1006:
    // whether the session is still there is asked of the API, which says why.
    if (!opened || code === 1008 || code >= 4000) {
      try {
        const response = await api("GET", "api/sessions/" + encodeURIComponent(sessionId));
        if (response.status === 404 || response.status === 401 || response.status === 403) {
          const body = await readJson(response);
          setConnection("lost", errorText(body, response), response.status === 404);
          return;
        }
      } catch (error) { /* the server is away: try again below */ }
    }
    const delay = reconnectDelay;
    reconnectDelay = Math.min(reconnectDelay * 2, RECONNECT_MAX_S);
    setConnection("reconnecting", "reconnecting…");
    setTimeout(connect, delay * 1000);
  }

  function handle(message) {
    if (message.type === M.hello) {
      restore(message);
      return;
    }
    switch (message.type) {
      case M.run_start: startRun(message.command); break;
      case M.event: addTraceLine(message.event); break;
      case M.tree: queueTree(message.tree); break;
      case M.plan: renderPlan(message); break;
      case M.frame: renderFrame(message.jpeg, message.t); break;
      case M.run_end: endRun(message.result, message.account); break;
      default: console.warn("cogplan: unknown message", message.type);
    }
  }

  // ---------------------------------------------------------------- session, connection, busy

  // `offerNew`: the session is gone (closed, or the server restarted): a link opens a new one.
  function setConnection(state, text, offerNew) {
    view.connection = state;
    document.body.dataset.connection = state;
    const line = $("connection");
    line.textContent = text || state;
    if (offerNew) {
      const link = document.createElement("a");
      link.href = "./" + (token ? "?token=" + encodeURIComponent(token) : "");
      link.textContent = "start a new session";
      line.append(" · ", link);
    }
  }

  function setSession(session) {
    if (!session) return;
    view.session = session;
    document.body.dataset.session = session.id;
    document.body.dataset.backend = session.backend;
    $("session-info").textContent = "session " + session.id + " · " + session.scene + " · " + session.backend + " backend";
    if (!view.frames) showCameraNote(session.backend);
  }

  let refusedTimer = null;

  function setBusy(busy, command) {
    view.busy = busy;
    view.busyText = busy ? "running “" + (command || "") + "”…" : "idle";
    document.body.dataset.busy = String(busy);
    $("stop").disabled = !busy;
    if (refusedTimer === null) showBusyText();
  }

  function showBusyText() {
    const line = $("busy");
    line.className = "status";
    line.textContent = view.busyText;
    line.title = view.busyText;
  }

  function noteRefused(text, failed) {
    const line = $("busy");
    line.className = "status " + (failed ? "failed" : "refused");
    line.textContent = text;
    line.title = text;
    clearTimeout(refusedTimer);
    refusedTimer = setTimeout(() => {
      refusedTimer = null;
      showBusyText();
    }, REFUSED_NOTE_MS);
  }

  // ---------------------------------------------------------------- hello: the run as it stands

  function restore(hello) {
    ({ kinds: K, statuses: S, messages: M } = hello.protocol);
    reconnectDelay = RECONNECT_FIRST_S;
    setConnection("connected");
    setSession(hello.session);
    const session = hello.session || {};
    view.hellos += 1;
    view.helloRunning = Boolean(session.running);
    document.body.dataset.hellos = view.hellos;

    $("trace").replaceChildren();
    $("trace").classList.remove("timed");
    view.traceLines = 0;
    forgetPlans();
    const command = session.command || (hello.result && hello.result.command);
    if (command) addTraceLine({ kind: K.run_start, message: command, data: {} });
    (hello.trace || []).forEach(addTraceLine);

    if (hello.tree) queueTree(hello.tree);
    if (hello.plan) {
      renderPlan(hello.plan);
    } else if (hello.result && hello.result.plans) {
      renderPlan({ plans: hello.result.plans, step: null });
    } else {
      renderPlan({ plans: [], step: null });
    }
    if (hello.frame) renderFrame(hello.frame, null);

    if (session.running) {
      setAccount(null, null);
      setBusy(true, session.command);
    } else {
      setBusy(false);
      if (hello.result || hello.account) endRun(hello.result, hello.account, true);
    }
  }

  let runStarts = 0;

  function startRun(command) {
    runStarts += 1;
    setBusy(true, command);
    setAccount(null, null);
    view.result = null;
    forgetPlans();
    renderPlanList();
    addTraceLine({ kind: K.run_start, message: command, data: {} });
  }

  let shownResult = null;  // which run's end is shown: the stream, the hello and the POST may each bring it

  function resultKey(result) {
    return result ? result.record_id || result.trace_id || JSON.stringify(result) : null;
  }

  // `fromHello`: the trace was just rebuilt and needs its last line again.
  function endRun(result, account, fromHello) {
    drawPendingTrees();  // the run's last trees before its end
    const key = resultKey(result);
    const again = key !== null && key === shownResult;
    shownResult = key;
    view.result = result || null;
    if (result && result.success) markAllDone();
    if (fromHello || !again) {
      addTraceLine({
        kind: K.run_end, message: result && result.error ? result.error.message : "",
        data: { status: result && result.success ? S.succeeded : S.failed },
      });
    }
    if (account || !again) setAccount(account || (result && result.error ? result.error.message : ""), result);
    clearTimeout(refusedTimer);  // a refusal while it ran is old news now
    refusedTimer = null;
    setBusy(false);
    if (!again) {
      view.runs += 1;
      document.body.dataset.runs = view.runs;
    }
  }

  function setAccount(text, result) {
    const box = $("account");
    box.textContent = text || "";
    box.className = result ? (result.success ? S.succeeded : S.failed) : "";
    view.account = text || null;
  }

  // ---------------------------------------------------------------- the tree (py_trees_js)

  const nodeNames = {};           // behaviour id -> its name as sent (py_trees_js keeps the escaped one)
  let pendingTrees = [];
  let drawScheduled = false;
  let lastStatuses = null;

  function createTreeViews() {
    canvas_graph = py_trees.canvas.create_graph();
    canvas_paper = py_trees.canvas.create_paper({ graph: canvas_graph });
    timeline_graph = py_trees.timeline.create_graph({ event_cache_limit: 100 });
    timeline_paper = py_trees.timeline.create_paper({
      timeline_graph: timeline_graph,
      canvas_graph: canvas_graph,
      canvas_paper: canvas_paper,
    });
    window.addEventListener("resize", () => {
      py_trees.canvas.on_window_resize(canvas_paper);
      py_trees.timeline.on_window_resize(timeline_paper);
    });
  }

  function statusesOf(tree) {
    return Object.keys(tree.behaviours).map((id) => id + ":" + tree.behaviours[id].status).join(",");
  }

  // Snapshots can come faster than jointjs draws them: those that only change feedback are
  // dropped in favour of the newest, while every change of status is drawn.
  function queueTree(tree) {
    if (!tree || !tree.behaviours) return;
    pendingTrees.push(tree);
    if (pendingTrees.length > QUEUED_TREES_LIMIT) pendingTrees.shift();  // a hidden tab draws no frames
    if (!drawScheduled) {
      drawScheduled = true;
      requestAnimationFrame(drawPendingTrees);
    }
  }

  function drawPendingTrees() {
    drawScheduled = false;
    if (!pendingTrees.length) return;
    const queued = pendingTrees;
    pendingTrees = [];
    let previous = lastStatuses;
    let kept = [];
    queued.forEach((tree, index) => {
      const statuses = statusesOf(tree);
      tree.changed = statuses !== previous ? "true" : "false";  // py_trees_js marks these on the timeline
      if (statuses !== previous || index === queued.length - 1) kept.push(tree);
      previous = statuses;
    });
    if (kept.length > TREES_PER_FRAME) kept = kept.slice(kept.length - TREES_PER_FRAME);
    kept.forEach(drawTree);
  }

  function drawTree(tree) {
    Object.keys(tree.behaviours).forEach((id) => { nodeNames[id] = tree.behaviours[id].name; });
    py_trees.timeline.add_tree_to_cache({
      timeline_graph: timeline_graph,
      canvas_graph: canvas_graph,
      canvas_paper: canvas_paper,
      tree: escapedTree(tree),
    });
    lastStatuses = statusesOf(tree);
    $("tree-empty").hidden = true;
    noteDrawnStatuses();
    view.trees += 1;
    document.body.dataset.trees = view.trees;
    renderNow(tree);
  }

  // What the canvas holds now (it may show an older tree the user picked on the timeline).
  function noteDrawnStatuses() {
    canvas_graph.getElements().forEach((element) => {
      const id = element.get("behaviour_id");
      const status = element.get("status");
      if (id === undefined || !status) return;
      const name = nodeNames[id] !== undefined ? nodeNames[id] : element.get("name");
      const seen = view.nodeStatuses[name] || (view.nodeStatuses[name] = []);
      if (!seen.includes(status)) {
        seen.push(status);
        view.statusPairs.push([name, status]);
      }
    });
  }

  // py_trees_js puts names, details and data into the page as HTML.
  function escapeHtml(text) {
    return String(text).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
  }

  function escapeValue(value) {
    if (typeof value === "string") return escapeHtml(value);
    if (Array.isArray(value)) return value.map(escapeValue);
    return value;
  }

  function escapedTree(tree) {
    const behaviours = {};
    Object.keys(tree.behaviours).forEach((id) => {
      const behaviour = Object.assign({}, tree.behaviours[id]);
      behaviour.name = escapeHtml(behaviour.name);
      const feedback = (behaviour.data || {}).Feedback;
      // A node's second line: its details, else what it last said it was doing.
      const details = behaviour.details !== undefined ? behaviour.details : feedback;
      if (details !== undefined && details !== "") behaviour.details = escapeHtml(details);
      const data = {};
      Object.keys(behaviour.data || {}).forEach((key) => { data[key] = escapeValue(behaviour.data[key]); });
      behaviour.data = data;
      behaviours[id] = behaviour;
    });
    return Object.assign({}, tree, { behaviours: behaviours });
  }

  // The line under the tree: the action running now and what it says it is doing.
  function renderNow(tree) {
    const behaviours = tree.behaviours;
    const running = Object.keys(behaviours).filter((id) => behaviours[id].status === "RUNNING");
    const leaf = running.find((id) => !(behaviours[id].children || []).some((child) =>
      behaviours[child] && behaviours[child].status === "RUNNING"));
    const line = $("now");
    line.replaceChildren();
    if (leaf !== undefined) {
      const name = document.createElement("b");
      name.textContent = behaviours[leaf].name;
      line.append(name);
      const feedback = (behaviours[leaf].data || {}).Feedback;
      if (feedback) line.append(" — " + feedback);
      return;
    }
    const children = new Set();
    Object.keys(behaviours).forEach((id) => (behaviours[id].children || []).forEach((c) => children.add(c)));
    const root = Object.keys(behaviours).find((id) => !children.has(id));
    if (root !== undefined) line.textContent = behaviours[root].name + ": " + behaviours[root].status.toLowerCase();
  }

  // ---------------------------------------------------------------- the plan

  // `plans` holds every plan made so far, in order: a stage's first and, after a replan, its
  // next; `step` indexes the newest. Each entry's stage is the message's for the newest, and
  // for older ones the stage of the trace's plan event of the same rank (planEventStages).
  // done: how many of an entry's steps are done; finished: stages whose stage_done came.
  // planSuccesses: the actions the trace saw succeed under each plan (so a late viewer sees
  // what a replaced plan got done).
  const emptyPlan = () => ({ entries: [], step: null, finished: new Set() });
  let plan = emptyPlan();
  let planEventStages = [];
  let planSuccesses = [];

  function forgetPlans() {
    plan = emptyPlan();
    planEventStages = [];
    planSuccesses = [];
  }

  function notePlanEvent(event) {
    const data = event.data || {};
    if (event.kind === K.plan && typeof event.stage === "number") {
      planEventStages.push(event.stage);
      planSuccesses.push([]);
    } else if (event.kind === K.action_end && data.status === S.succeeded && !data.recover && planSuccesses.length) {
      planSuccesses[planSuccesses.length - 1].push(data.action);
      renderPlanList();
    } else if (event.kind === K.stage_done && typeof event.stage === "number") {
      plan.finished.add(event.stage);
      renderPlanList();
    }
  }

  // How many of `steps`, from the first, the trace saw succeed in order.
  function stepsSucceeded(steps, successes) {
    let count = 0;
    successes.forEach((action) => {
      if (count < steps.length && steps[count] === action) count += 1;
    });
    return count;
  }

  function renderPlan(message) {
    const plans = message.plans || [];
    const last = plans.length - 1;
    const step = message.step === undefined ? null : message.step;
    const entries = plans.map((steps, index) => {
      const known = plan.entries[index];
      const same = known !== undefined && JSON.stringify(known.steps) === JSON.stringify(steps);
      let stage = same ? known.stage : null;
      if (index === last && typeof message.stage === "number") stage = message.stage;
      else if (stage === null && planEventStages[index] !== undefined) stage = planEventStages[index];
      return { steps: steps, stage: stage, done: same ? known.done : 0 };
    });
    if (last >= 0 && step !== null) entries[last].done = Math.max(entries[last].done, step);
    plan = { entries: entries, step: step, finished: plan.finished };
    renderPlanList();
  }

  // A plan a later one replaced: a replan of the same stage.
  function superseded(index) {
    const stage = plan.entries[index].stage;
    return stage !== null && plan.entries.slice(index + 1).some((entry) => entry.stage === stage);
  }

  function markAllDone() {
    plan.entries.forEach((entry, index) => {
      if (!superseded(index)) entry.done = entry.steps.length;
    });
    plan.step = null;
    renderPlanList();
  }

  function renderPlanList() {
    const list = $("plan");
    list.replaceChildren();
    let number = 0;
    let current = null;
    let doneCount = 0;
    const entries = plan.entries;
    entries.forEach((entry, index) => {
      entry.done = Math.max(entry.done, stepsSucceeded(entry.steps, planSuccesses[index] || []));
      const newest = index === entries.length - 1;
      const replaced = superseded(index);
      const replan = index > 0 && entry.stage !== null && entries[index - 1].stage === entry.stage;
      if (entries.length > 1) {
        const heading = document.createElement("li");
        heading.className = "stage";
        heading.textContent = (entry.stage !== null ? "stage " + (entry.stage + 1) : "plan " + (index + 1)) +
          (replan ? " · replanned from what was seen" : "");
        list.append(heading);
      }
      // An older plan that no replan replaced belongs to a stage that is over.
      const finished = !replaced && (plan.finished.has(entry.stage) || !newest);
      entry.steps.forEach((step, position) => {
        const item = document.createElement("li");
        number += 1;
        item.value = number;
        item.textContent = step;
        item.className = "step";
        if (finished || position < entry.done) {
          item.classList.add("done");
          doneCount += 1;
        } else if (replaced) {
          item.classList.add("dropped");
        } else if (newest && position === plan.step) {
          item.classList.add("current");
          current = step;
        }
        list.append(item);
      });
    });
    if (entries.length && !number) {
      const item = document.createElement("li");
      item.className = "stage";
      item.textContent = "nothing to do: the goal already holds";
      list.append(item);
    }
    const shown = list.querySelector("li.current");
    if (shown) shown.scrollIntoView({ block: "nearest" });
    view.planSteps = number;
    view.currentStep = current;
    if (current !== null && !view.currentSteps.includes(current)) view.currentSteps.push(current);
    view.doneSteps = doneCount;
  }

  // ---------------------------------------------------------------- the trace

  function addTraceLine(event) {
    if (!event || event.kind === K.feedback) return;  // feedback shows on the line under the tree
    const data = event.data || {};
    notePlanEvent(event);
    const list = $("trace");
    const item = document.createElement("li");
    item.className = event.kind + (data.status ? " " + data.status : "");
    const when = document.createElement("span");
    when.className = "t";
    when.textContent = typeof data.t === "number" ? data.t.toFixed(1) + " s" : "";
    if (when.textContent) list.classList.add("timed");  // a simulating backend: the column of times shows
    const kind = document.createElement("span");
    kind.className = "kind";
    kind.textContent = event.kind.replace("_", " ");
    const text = document.createElement("span");
    text.className = "message";
    text.textContent = event.kind === K.run_end ? data.status +
      (event.message ? ": " + event.message : "") : (event.message || "");
    item.append(when, kind, text);
    list.append(item);
    while (list.childElementCount > TRACE_LIMIT) list.firstElementChild.remove();
    if (traceFollows) list.scrollTop = list.scrollHeight;
    view.traceLines += 1;
  }

  // The trace keeps its newest line in sight unless the user has scrolled back to read.
  let traceFollows = true;

  function watchTraceScrolling() {
    const list = $("trace");
    list.addEventListener("scroll", () => {
      traceFollows = list.scrollTop + list.clientHeight >= list.scrollHeight - 4;
    });
    new ResizeObserver(() => {
      if (traceFollows) list.scrollTop = list.scrollHeight;
    }).observe(list);
  }

  // ---------------------------------------------------------------- the camera

  const seenFrames = new Set();
  let frameHash = null;

  // FNV-1a over the base64 text: enough to tell frames apart without keeping them.
  function hashText(text) {
    let hash = 0x811c9dc5;
    for (let i = 0; i < text.length; i++) {
      hash ^= text.charCodeAt(i);
      hash = Math.imul(hash, 0x01000193);
    }
    return hash >>> 0;
  }

  function showCameraNote(backend) {
    const camera = $("camera");
    camera.hidden = true;  // until a frame has loaded
    $("camera-note").textContent = backend === "symbolic" ? NO_CAMERA : "camera: waiting for the first frame";
  }

  function renderFrame(jpeg, t) {
    if (!jpeg) return;
    const camera = $("camera");
    frameHash = hashText(jpeg);
    camera.dataset.t = t === null || t === undefined ? "" : String(t);
    camera.src = "data:image/jpeg;base64," + jpeg;
  }

  function frameShown() {
    const camera = $("camera");
    camera.hidden = false;
    view.frames += 1;
    if (frameHash !== null) seenFrames.add(frameHash);
    view.distinctFrames = seenFrames.size;
    document.body.dataset.frames = view.frames;
    const t = camera.dataset.t;
    $("camera-note").textContent = t ? "camera · " + Number(t).toFixed(1) + " s simulated" : "camera";
  }

  // ---------------------------------------------------------------- commands

  async function sendCommand() {
    const input = $("command");
    const text = input.value.trim();
    if (!text || !sessionId) return;
    input.value = "";
    setBusy(true, text);
    let response;
    try {
      response = await api("POST", "api/sessions/" + encodeURIComponent(sessionId) + "/commands", { command: text });
    } catch (error) {
      // The connection dropped; the run goes on at the server and the stream's hello will show it.
      return;
    }
    const body = await readJson(response);
    if (response.ok) {
      // The stream brings the end with its account; without the stream, the answer is shown.
      const starts = runStarts;
      setTimeout(() => {
        if (body && resultKey(body) !== shownResult && runStarts === starts) endRun(body, null);
      }, STREAM_GRACE_MS);
      return;
    }
    if (!input.value) input.value = text;  // give the command back to edit or resend
    if (response.status === 409) {
      noteRefused("the session is busy: " + errorText(body, response));
      setBusy(true, view.session && view.session.command);
      refreshSession();
    } else {
      noteRefused(errorText(body, response), true);
      setBusy(false);
    }
  }

  async function refreshSession() {
    try {
      const response = await api("GET", "api/sessions/" + encodeURIComponent(sessionId));
      if (!response.ok) return;
      const session = await response.json();
      setSession(session);
      setBusy(Boolean(session.running), session.command);
    } catch (error) { /* the stream will say */ }
  }

  async function cancelRun() {
    try {
      const response = await api("POST", "api/sessions/" + encodeURIComponent(sessionId) + "/cancel", {});
      const body = await readJson(response);
      if (!response.ok) noteRefused(errorText(body, response), true);
      else noteRefused(body && body.cancelled ? "stopping…" : "nothing to stop");
    } catch (error) {
      noteRefused("the server cannot be reached", true);
    }
  }

  // ---------------------------------------------------------------- start

  async function openSession() {
    if (sessionId) {
      const response = await api("GET", "api/sessions/" + encodeURIComponent(sessionId));
      const body = await readJson(response);
      if (response.status === 404) {
        setConnection("lost", errorText(body, response), true);
        return false;
      }
      if (!response.ok) throw new Error(errorText(body, response));
      setSession(body);
      setBusy(Boolean(body.running), body.command);
      return true;
    }
    const response = await api("POST", "api/sessions", {});
    const body = await readJson(response);
    if (!response.ok) throw new Error(errorText(body, response));
    sessionId = body.id;
    params.set("session", sessionId);
    history.replaceState(null, "", "?" + params.toString() + location.hash);
    setSession(Object.assign({ running: false, command: null }, body));
    setBusy(false);
    return true;
  }

  async function start() {
    createTreeViews();
    $("camera").addEventListener("load", frameShown);
    $("command-form").addEventListener("submit", (event) => {
      event.preventDefault();
      sendCommand();
    });
    $("stop").addEventListener("click", cancelRun);
    watchTraceScrolling();
    renderPlanList();
    for (let delay = RECONNECT_FIRST_S; ; delay = Math.min(delay * 2, RECONNECT_MAX_S)) {
      try {
        if (!(await openSession())) return;
        break;
      } catch (error) {
        if (error instanceof TypeError) {  // no answer from the server: try again
          setConnection("reconnecting", "reconnecting… (in " + delay + " s)");
          await new Promise((resolve) => setTimeout(resolve, delay * 1000));
          continue;
        }
        setConnection("lost", error.message);
        return;
      }
    }
    connect();
    $("command").focus();
  }

  start();
})();
