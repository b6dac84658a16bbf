/*
 * A classic script, run before the page's module: where the module cannot load, the page says why
 * instead of staying blank. The usual cause is a frame sandboxed without allow-same-origin: its
 * origin is opaque ("null"), so the browser fetches module scripts with CORS, and a server that
 * sends no Access-Control-Allow-Origin header has them refused (docs/fault-drills.md, Sandboxed
 * frames). A classic script is fetched without CORS, so this one runs there too.
 */
(function () {
  window.addEventListener(
    'error',
    function (event) {
      var script = event.target;
      if (!(script instanceof HTMLScriptElement) || script.type !== 'module') return;
      var text =
        window.origin === 'null'
          ? 'The simulation could not load: this frame is sandboxed without allow-same-origin, so its origin is opaque and the browser loads the scripts with CORS, which this server does not allow. Serve the files with the header "Access-Control-Allow-Origin: *", or add allow-same-origin to the frame\'s sandbox attribute.'
          : 'The simulation could not load: its script ' + script.src + ' was refused or not found. Check that the page is served with its scripts beside it.';
      console.error(text);
      var note = document.createElement('p');
      note.className = 'sph-load-failure';
      note.setAttribute('role', 'alert');
      note.style.cssText = 'margin:0;padding:12px 16px;font:13px/1.4 system-ui,sans-serif;color:#e8edf3;background:#1b1f25;';
      note.textContent = text;
      document.body.append(note);
    },
    true,
  );
})();
