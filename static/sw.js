// The team leader's page without signal. Network first: every look with signal shows (and
// keeps) the latest publication; without one, the copy kept at the last look is shown with
// "saved at HH:MM — may be out of date". It controls /team (its scope) and, from that page,
// the stylesheet. No framework: the Cache API and fetch only.
"use strict";

var CACHE = "harvest-team-v1";
var SAVED_AT = "x-harvest-saved-at";
// The page's empty marker that the copy's notice replaces (templates/team_plan.html). Its
// data-notice is the notice in the page's language, "{time}" standing for the time it was
// saved, so that the copy says it in the language it was saved in.
var MARKER = /<p id="saved-copy" class="saved-copy" role="status" hidden data-notice="([^"<>]*)"><\/p>/;

self.addEventListener("install", function () { self.skipWaiting(); });
self.addEventListener("activate", function (event) { event.waitUntil(self.clients.claim()); });

function kept(request) {
  var url = new URL(request.url);
  if (request.method !== "GET" || url.origin !== self.location.origin) { return false; }
  return request.mode === "navigate" || url.pathname === "/static/app.css";
}

function two(n) { return (n < 10 ? "0" : "") + n; }

// The response stored with the moment it was fetched, in a header of its own.
function stamped(response) {
  return response.clone().blob().then(function (body) {
    var headers = new Headers(response.headers);
    headers.set(SAVED_AT, String(Date.now()));
    return new Response(body, { status: response.status, statusText: response.statusText, headers: headers });
  });
}

// A kept page with the notice that it is a copy.
function asCopy(response) {
  var saved = new Date(Number(response.headers.get(SAVED_AT)));
  var type = response.headers.get("content-type") || "";
  if (type.indexOf("text/html") === -1) { return Promise.resolve(response); }
  return response.text().then(function (html) {
    var time = two(saved.getHours()) + ":" + two(saved.getMinutes());
    var copy = html.replace(MARKER, function (marker, notice) {
      return '<p id="saved-copy" class="saved-copy" role="status">' + notice.replace("{time}", time) + "</p>";
    });
    return new Response(copy, { status: 200, headers: response.headers });
  });
}

self.addEventListener("fetch", function (event) {
  var request = event.request;
  if (!kept(request)) { return; }
  event.respondWith(fetch(request).then(function (response) {
    // Only a page as it was shown is kept: not a login page after a redirect, not an error.
    if (response.ok && !response.redirected) {
      var copy = stamped(response).then(function (stored) {
        return caches.open(CACHE).then(function (cache) { return cache.put(request, stored); });
      });
      event.waitUntil(copy);
    }
    return response;
  }).catch(function (error) {
    return caches.open(CACHE).then(function (cache) { return cache.match(request); }).then(function (found) {
      if (!found) { throw error; }
      return asCopy(found);
    });
  }));
});
