/* raymite-page.js - the page around raymite.js: the canvas, the console
 * panel, keys in the firmware's codes, the program chooser (bundled
 * examples, file picker, drag and drop, ?prog=), the files in IndexedDB,
 * Stop, and the test hooks <body data-state data-frames>.
 *
 * Module.raymite is the platform's other half (src/platform/web.c reads
 * events from it and calls present, yieldNow, nextFrame, sleep, console).
 *
 * URL parameters: prog=PATH (a program to run at once, e.g.
 * examples/demo.bas), frames=N (end the run after N presented frames, like
 * --frames; the test hook), scale=S (display pixel size). */
"use strict";

(function () {
  var params = new URLSearchParams(location.search);
  var DIR = "/sd"; /* the program's folder: persisted in IndexedDB */
  var MAX_PROGRAM = 1024 * 1024;
  var body = document.body;
  var canvas = document.getElementById("screen");
  var ctx = canvas.getContext("2d");
  var consoleEl = document.getElementById("console");
  var statusEl = document.getElementById("status");
  var stopBtn = document.getElementById("stop");
  var runBtn = document.getElementById("run");
  var select = document.getElementById("examples");
  var fileInput = document.getElementById("file");
  var running = null; /* the promise of the running program */
  var ready = false;
  var examples = [];
  var wakers = []; /* resolve functions of waits a Stop cuts short */

  function setState(s, text) {
    body.dataset.state = s;
    statusEl.textContent = text || s;
  }

  /* ---- console panel ---- */
  var CONSOLE_MAX = 200000;
  function consoleText(text, isErr) {
    var node = isErr ? document.createElement("span") : document.createTextNode(text);
    if (isErr) {
      node.className = "err";
      node.textContent = text;
    }
    consoleEl.appendChild(node);
    while (consoleEl.textContent.length > CONSOLE_MAX && consoleEl.firstChild)
      consoleEl.removeChild(consoleEl.firstChild);
    consoleEl.scrollTop = consoleEl.scrollHeight;
  }

  /* ---- display ---- */
  var scaleParam = parseInt(params.get("scale") || "0", 10);
  function fitScale(w, h) {
    if (scaleParam > 0)
      return scaleParam;
    var avail = Math.max(1, Math.min(window.innerWidth - 32, 1920));
    var s = Math.floor(avail / w);
    return Math.max(1, Math.min(s, 4, Math.floor(Math.max(480, window.innerHeight - 200) / h) || 1));
  }
  function present(ptr, w, h, frames) {
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
      var s = fitScale(w, h);
      canvas.style.width = w * s + "px";
      canvas.style.height = h * s + "px";
    }
    var px = new Uint8ClampedArray(Module.HEAPU8.buffer, ptr, w * h * 4);
    ctx.putImageData(new ImageData(px, w, h), 0, 0);
    body.dataset.frames = String(frames);
  }

  /* ---- waits (web.c's yields) ---- */
  var channel = new MessageChannel();
  var tasks = [];
  channel.port1.onmessage = function () {
    var t = tasks.shift();
    if (t) t();
  };
  function yieldNow() {
    return new Promise(function (r) {
      tasks.push(r);
      channel.port2.postMessage(0);
    });
  }
  function nextFrame() {
    return new Promise(function (r) {
      wakers.push(r);
      requestAnimationFrame(function () { r(); });
    });
  }
  function sleep(ms) {
    return new Promise(function (r) {
      wakers.push(r);
      setTimeout(r, ms);
    });
  }
  function wakeAll() {
    var w = wakers;
    wakers = [];
    w.forEach(function (r) { r(); });
  }

  /* ---- keys: the firmware's codes (the manual's key code table) ---- */
  var events = [];
  var SPECIAL = {
    Backspace: [8, 8], Tab: [9, 159], Enter: [13, 13], NumpadEnter: [13, 13],
    Escape: [27, 27], Delete: [127, 160], ArrowUp: [128, 128],
    ArrowDown: [129, 161], ArrowLeft: [130, 130], ArrowRight: [131, 163],
    Insert: [132, 132], Home: [134, 134], End: [135, 135], PageUp: [136, 136],
    PageDown: [137, 137], PrintScreen: [157, 157], Pause: [158, 158]
  };
  var MOD_BITS = {
    AltLeft: 1, ControlLeft: 2, MetaLeft: 4, ShiftLeft: 8,
    AltRight: 16, ControlRight: 32, MetaRight: 64, ShiftRight: 128
  };
  var mods = 0;
  var ids = {};
  var nextId = 1;
  var held = {};
  function keyId(code) {
    if (!ids[code]) ids[code] = nextId++;
    return ids[code];
  }
  function keyCode(e) {
    var shift = e.shiftKey;
    var sp = SPECIAL[e.code] || SPECIAL[e.key];
    if (sp) return shift ? sp[1] : sp[0];
    var f = /^F([1-9]|1[0-2])$/.exec(e.key);
    if (f) return 144 + parseInt(f[1], 10) + (shift ? 64 : 0);
    if (e.ctrlKey && /^Key[A-Z]$/.test(e.code))
      return e.code.charCodeAt(3) - 64;
    if (e.key.length === 1) {
      var c = e.key.charCodeAt(0);
      if (c >= 32 && c < 127) return c;
    }
    return 0;
  }
  function lockBits(e) {
    return (e.getModifierState("CapsLock") ? 1 : 0) |
           (e.getModifierState("NumLock") ? 2 : 0) |
           (e.getModifierState("ScrollLock") ? 4 : 0);
  }
  function onKey(e, down) {
    if (!running) return;
    var t = e.target;
    if (t && (t.tagName === "INPUT" || t.tagName === "SELECT" || t.tagName === "BUTTON") &&
        e.key !== "Escape")
      return;
    if (MOD_BITS[e.code]) {
      if (down) mods |= MOD_BITS[e.code]; else mods &= ~MOD_BITS[e.code];
    }
    var id = keyId(e.code || e.key);
    var bits = mods | lockBits(e) << 8 | (e.repeat ? 0x10000 : 0);
    if (down) {
      if (e.ctrlKey && e.code === "KeyC") { stop(); e.preventDefault(); return; }
      var code = keyCode(e);
      if (code) events.push([1, code, code, id, bits]);
      if (code) held[id] = 1;
      if (code === 27) wakeAll(); /* Esc may stop: end a wait now */
    } else {
      if (held[id]) { delete held[id]; events.push([2, 0, 0, id, bits]); }
    }
    e.preventDefault();
  }
  window.addEventListener("keydown", function (e) { onKey(e, true); });
  window.addEventListener("keyup", function (e) { onKey(e, false); });
  window.addEventListener("blur", function () { /* let go of every key */
    Object.keys(held).forEach(function (id) { events.push([2, 0, 0, +id, 0]); });
    held = {};
    mods = 0;
  });

  /* ---- sound: web.c's mixer frames, queued back to back ---- */
  var actx = null, audioNext = 0;
  var audioStats = { frames: 0, peak: 0, left: [] }; /* for the tests */
  function audioStart() { /* on a user gesture: browsers start audio then */
    try {
      if (!actx) actx = new AudioContext();
      if (actx.state !== "running") actx.resume();
    } catch (e) { actx = null; }
  }
  function audioPlay(ptr, n, rate) {
    audioStart();
    if (!actx || actx.state !== "running") return 0;
    var buf = actx.createBuffer(2, n, rate);
    var l = buf.getChannelData(0), r = buf.getChannelData(1);
    var src = new Int16Array(Module.HEAPU8.buffer, ptr, n * 2);
    for (var i = 0; i < n; i++) {
      l[i] = src[2 * i] / 32768;
      r[i] = src[2 * i + 1] / 32768;
      var a = Math.abs(l[i]);
      if (a > audioStats.peak) audioStats.peak = a;
      if (audioStats.left.length < 44100) audioStats.left.push(src[2 * i]);
    }
    audioStats.frames += n;
    var node = actx.createBufferSource();
    node.buffer = buf;
    node.connect(actx.destination);
    var now = actx.currentTime;
    if (audioNext < now + 0.005 || audioNext > now + 0.5)
      audioNext = now + 0.02; /* an underrun or a stall: start afresh */
    node.start(audioNext);
    audioNext += n / rate;
    return 1;
  }
  ["keydown", "mousedown", "touchstart"].forEach(function (t) {
    window.addEventListener(t, audioStart, true);
  });

  function stop() {
    if (!running) return;
    events.push([3, 0, 0, 0, 0]);
    wakeAll();
  }

  /* ---- files ---- */
  function fs() { return Module.FS; }
  var syncing = false, syncAgain = false;
  function persist() { /* the program's folder to IndexedDB */
    if (syncing) { syncAgain = true; return; }
    syncing = true;
    fs().syncfs(false, function (err) {
      syncing = false;
      if (err) consoleText("raymite: cannot save files to the browser's storage: " + err + "\n", true);
      if (syncAgain) { syncAgain = false; persist(); }
    });
  }
  function writeFiles(files) {
    files.forEach(function (f) {
      fs().writeFile(DIR + "/" + f.name, f.data);
    });
  }
  function baseName(p) {
    return p.replace(/[?#].*$/, "").split("/").pop() || "program.bas";
  }

  /* ---- running ---- */
  /* Each request to run a program gets a number; only the latest one's
   * outcome is shown in data-state (an earlier run that a new one stopped
   * ends quietly). */
  var requested = 0;
  function outcome(my, state, text) {
    if (my === requested) setState(state, text);
  }

  async function run(files, progName, my) {
    if (!ready) return;
    if (running) { stop(); await running; }
    var prog = files.filter(function (f) { return f.name === progName; })[0];
    consoleEl.textContent = "";
    if (prog && prog.data.length > MAX_PROGRAM) {
      consoleText("raymite: " + progName + " is " + prog.data.length +
                  " bytes: programs are limited to " + MAX_PROGRAM + " bytes here\n", true);
      outcome(my, "error");
      return;
    }
    try {
      writeFiles(files);
    } catch (e) {
      consoleText("raymite: cannot store " + progName + ": " + e + "\n", true);
      outcome(my, "error");
      return;
    }
    if (my !== requested) return; /* a newer request came while this one waited */
    events.length = 0;
    body.dataset.frames = "0";
    setState("running", "running " + progName);
    stopBtn.disabled = false;
    canvas.focus();
    var frames = parseInt(params.get("frames") || "0", 10) || 0;
    var saver = setInterval(persist, 2000);
    var done;
    running = new Promise(function (r) { done = r; });
    var code = 1;
    try {
      code = await Module.ccall("raymite_web_run", "number", ["string", "number"],
                                [DIR + "/" + progName, frames], { async: true });
    } catch (e) {
      consoleText("raymite: the program stopped the page's runtime: " + e + "\n", true);
      code = 1;
    }
    clearInterval(saver);
    persist();
    stopBtn.disabled = true;
    running = null;
    wakeAll();
    body.dataset.code = String(code);
    outcome(my, code === 1 ? "error" : "ended",
            code === 1 ? "error" : code === 130 ? "stopped" : "ended");
    done();
  }

  async function fetchBytes(url) {
    var r = await fetch(url);
    if (!r.ok) throw new Error(url + ": " + r.status + " " + r.statusText);
    return new Uint8Array(await r.arrayBuffer());
  }

  var exampleFiles = null;
  async function loadExamples() { /* every bundled file, once */
    if (!exampleFiles)
      exampleFiles = await Promise.all(examples.map(async function (n) {
        return { name: n, data: await fetchBytes("examples/" + n) };
      }));
    return exampleFiles;
  }

  async function runUrl(url) {
    var my = ++requested;
    setState("loading", "loading " + url);
    try {
      var m = /^(?:\.\/)?examples\/([^/]+)$/.exec(url);
      if (m && examples.indexOf(m[1]) >= 0) {
        await run(await loadExamples(), m[1], my);
      } else {
        var name = baseName(url);
        await run([{ name: name, data: await fetchBytes(url) }], name, my);
      }
    } catch (e) {
      consoleText("raymite: cannot load " + url + ": " + e.message + "\n", true);
      outcome(my, "error");
    }
  }

  async function runLocal(fileList) {
    var list = Array.prototype.slice.call(fileList);
    var my = ++requested;
    setState("loading", "loading");
    var progFile = list.filter(function (f) { return /\.bas$/i.test(f.name); })[0] || list[0];
    if (!progFile) {
      outcome(my, "ended", "nothing to run");
      return;
    }
    /* a program over the limit is refused before it is read (a dropped
     * file of a gigabyte must not be loaded into the page's memory) */
    if (progFile.size > MAX_PROGRAM) {
      if (running) { stop(); await running; }
      consoleEl.textContent = "";
      consoleText("raymite: " + progFile.name + " is " + progFile.size +
                  " bytes: programs are limited to " + MAX_PROGRAM + " bytes here\n", true);
      outcome(my, "error");
      return;
    }
    try {
      var files = await Promise.all(list.map(async function (f) {
        return { name: f.name, data: new Uint8Array(await f.arrayBuffer()) };
      }));
    } catch (e) {
      consoleText("raymite: cannot read " + progFile.name + ": " + e + "\n", true);
      outcome(my, "error");
      return;
    }
    await run(files, progFile.name, my);
  }

  runBtn.addEventListener("click", function () {
    if (select.value) runUrl("examples/" + select.value);
  });
  stopBtn.addEventListener("click", stop);
  fileInput.addEventListener("change", function () {
    if (fileInput.files.length) runLocal(fileInput.files);
    fileInput.value = "";
  });
  document.addEventListener("dragover", function (e) {
    e.preventDefault();
    body.classList.add("drag");
  });
  document.addEventListener("dragleave", function () { body.classList.remove("drag"); });
  document.addEventListener("drop", function (e) {
    e.preventDefault();
    body.classList.remove("drag");
    if (e.dataTransfer && e.dataTransfer.files.length) runLocal(e.dataTransfer.files);
  });

  async function start() {
    try {
      examples = await (await fetch("examples/index.json")).json();
    } catch (e) {
      examples = [];
    }
    examples.filter(function (n) { return /\.bas$/i.test(n); }).forEach(function (n) {
      var o = document.createElement("option");
      o.value = o.textContent = n;
      if (n === "demo.bas") o.selected = true;
      select.appendChild(o);
    });
    var FS = fs();
    try { FS.mkdir(DIR); } catch (e) { /* exists */ }
    FS.mount(FS.filesystems.IDBFS, {}, DIR);
    FS.syncfs(true, function (err) {
      if (err) consoleText("raymite: the browser's storage is not available (" + err +
                           "); files last until the page is closed\n", true);
      FS.chdir(DIR);
      ready = true;
      setState("ended", "ready");
      var prog = params.get("prog");
      if (prog) runUrl(prog);
    });
  }

  window.Module = {
    raymite: {
      events: events, present: present, yieldNow: yieldNow,
      nextFrame: nextFrame, sleep: sleep, console: consoleText,
      audioPlay: audioPlay, audioStats: audioStats
    },
    print: function (t) { consoleText(t + "\n", false); },
    printErr: function (t) { consoleText(t + "\n", true); },
    onRuntimeInitialized: start,
    onAbort: function (what) {
      consoleText("raymite: the runtime stopped: " + what + "\n", true);
      setState("error");
    }
  };
  /* exposed for drivers and the console: run a URL, stop */
  window.raymitePage = { runUrl: runUrl, stop: stop };
})();
