// The team leader's page: registers the service worker that keeps a copy of it for when the
// field has no signal (static/sw.js, served at /sw.js).
(function () {
  "use strict";
  if (!("serviceWorker" in navigator)) { return; }
  navigator.serviceWorker.register("/sw.js", { scope: "/team" }).catch(function (error) {
    console.warn("no offline copy of this page:", error);
  });
})();
