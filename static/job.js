// Follows the long jobs a page started, in place (src/web/job_page.rs). Each box marked
// `data-jobs` (templates/_job_progress.html) is read from /api/v1/jobs once a second: its bar
// and its text move. When one of its jobs ends, the page is fetched again and merged into the
// page shown, node by node, so that the result appears where the person is: their scroll
// position, an open disclosure and whatever they typed or chose are kept. The page's live
// region (#job-announce, outside <main>) then says what finished. Without this script the
// box's "Refresh" link does the same by hand; no page reloads itself.
(function () {
  "use strict";
  var EVERY_MS = 1000;
  var MOST_MS = 10000;
  var wait = EVERY_MS;
  // Per box (by its keys): how many of its jobs had ended at the last look.
  var ended = {};
  // Per box (by what it says runs): whether a job of it failed, at the last look.
  var failed = {};

  function boxes() {
    return Array.prototype.slice.call(document.querySelectorAll("[data-jobs]"));
  }

  function showLinks(shown) {
    boxes().forEach(function (box) {
      var link = box.querySelector(".job-refresh");
      if (link) { link.hidden = !shown; }
    });
  }

  function show(box, answer) {
    var bar = box.querySelector("progress");
    if (bar) {
      if (answer.percent === null) {
        bar.removeAttribute("value");
        bar.textContent = "";
      } else {
        bar.value = answer.percent;
        bar.textContent = answer.percent + " %";
      }
    }
    var text = box.querySelector(".job-text");
    if (text) { text.textContent = answer.text; }
  }

  function endedOf(answer) {
    return answer.jobs.filter(function (job) {
      return job.state !== "queued" && job.state !== "running";
    }).length;
  }

  // A form control whose value the person changed, or is changing: never replaced.
  function touched(node) {
    if (node === document.activeElement && /^(INPUT|SELECT|TEXTAREA)$/.test(node.nodeName)) {
      return true;
    }
    if (node.nodeName === "INPUT") {
      return node.value !== node.defaultValue || node.checked !== node.defaultChecked;
    }
    if (node.nodeName === "TEXTAREA") { return node.value !== node.defaultValue; }
    if (node.nodeName === "SELECT") {
      return Array.prototype.some.call(node.options, function (option) {
        return option.selected !== option.defaultSelected;
      });
    }
    return false;
  }

  function syncAttributes(node, next) {
    Array.prototype.slice.call(node.attributes).forEach(function (attribute) {
      // A disclosure stays as the person left it.
      if (attribute.name !== "open" && !next.hasAttribute(attribute.name)) {
        node.removeAttribute(attribute.name);
      }
    });
    Array.prototype.forEach.call(next.attributes, function (attribute) {
      if (attribute.name !== "open" && node.getAttribute(attribute.name) !== attribute.value) {
        node.setAttribute(attribute.name, attribute.value);
      }
    });
  }

  // The child of `parent` from `from` on whose id is `id`.
  function childWithId(parent, id, from) {
    for (var i = from; i < parent.childNodes.length; i += 1) {
      if (parent.childNodes[i].id === id) { return parent.childNodes[i]; }
    }
    return null;
  }

  // Makes `node` (of this page) like `next` (of the page fetched again), changing only what
  // differs; children are matched by id where they have one, else by position.
  function morph(node, next) {
    if (node.nodeType !== next.nodeType || node.nodeName !== next.nodeName) {
      node.parentNode.replaceChild(document.importNode(next, true), node);
      return;
    }
    if (node.nodeType !== Node.ELEMENT_NODE) {
      if (node.nodeValue !== next.nodeValue) { node.nodeValue = next.nodeValue; }
      return;
    }
    if (touched(node)) { return; }
    syncAttributes(node, next);
    var wanted = next.childNodes;
    for (var i = 0; i < wanted.length; i += 1) {
      var have = node.childNodes[i] || null;
      if (wanted[i].id) {
        var same = childWithId(node, wanted[i].id, i);
        if (same && same !== have) {
          node.insertBefore(same, have);
          have = same;
        }
      }
      if (have) {
        morph(have, wanted[i]);
      } else {
        node.appendChild(document.importNode(wanted[i], true));
      }
    }
    while (node.childNodes.length > wanted.length) { node.removeChild(node.lastChild); }
  }

  function announce(text) {
    var region = document.getElementById("job-announce");
    if (region) { region.textContent = text; }
  }

  function whats() {
    return boxes().map(function (box) { return box.getAttribute("data-job-what"); });
  }

  // Fetches the page again and merges it in; says what is no longer running.
  function merge() {
    var before = whats();
    return fetch(location.href, { credentials: "same-origin", headers: { Accept: "text/html" } })
      .then(function (response) {
        // Signed out meanwhile (the login page) or an error: leave the page as it is.
        if (!response.ok || response.redirected) { throw new Error("the page answered " + response.status); }
        return response.text();
      })
      .then(function (html) {
        var fresh = new DOMParser().parseFromString(html, "text/html");
        var main = document.querySelector("main");
        var next = fresh.querySelector("main");
        if (!main || !next) { throw new Error("no <main> to merge"); }
        // What the person is looking at stays where it is on the screen, whatever grew or
        // shrank above it.
        var seen = document.elementFromPoint(Math.floor(window.innerWidth / 2), 1);
        var top = seen ? seen.getBoundingClientRect().top : 0;
        morph(main, next);
        if (seen && document.contains(seen)) { window.scrollBy(0, seen.getBoundingClientRect().top - top); }
        document.title = fresh.title;
        showLinks(false);
        var after = whats();
        var gone = before.filter(function (what) { return after.indexOf(what) === -1; });
        if (gone.length > 0) {
          // The words are the page's, in its language (templates/base.html).
          var region = document.getElementById("job-announce") || { dataset: {} };
          announce(gone.map(function (what) {
            return what + ": " + (failed[what] ? region.dataset.stopped : region.dataset.finished);
          }).join(" "));
        }
      });
  }

  function look(box) {
    var keys = JSON.parse(box.getAttribute("data-jobs"));
    var query = keys.map(function (key) { return "key=" + encodeURIComponent(key); }).join("&");
    return fetch("/api/v1/jobs?" + query, { credentials: "same-origin", headers: { Accept: "application/json" } })
      .then(function (response) {
        if (!response.ok) { throw new Error("the jobs answered " + response.status); }
        return response.json();
      })
      .then(function (answer) {
        show(box, answer);
        var id = box.getAttribute("data-jobs");
        var now = endedOf(answer);
        var moved = now > (ended[id] || 0);
        ended[id] = now;
        failed[box.getAttribute("data-job-what")] = answer.jobs.some(function (job) { return job.state === "failed"; });
        return { moved: moved, active: answer.active };
      });
  }

  function tick() {
    var list = boxes();
    if (list.length === 0) { return; }
    var idle = [];
    Promise.all(list.map(look))
      .then(function (answers) {
        answers.forEach(function (answer, i) {
          if (!answer.active) { idle.push(list[i].getAttribute("data-jobs")); }
        });
        if (answers.some(function (answer) { return answer.moved || !answer.active; })) { return merge(); }
        return null;
      })
      .then(function () {
        // A page fetched again that still shows jobs that ended (a copy kept somewhere on
        // the way, say) is looked at less and less often.
        var stale = boxes().some(function (box) { return idle.indexOf(box.getAttribute("data-jobs")) !== -1; });
        wait = stale ? Math.min(wait * 2, MOST_MS) : EVERY_MS;
        setTimeout(tick, wait);
      }, function (error) {
        // The server away or the session over: look less often, and offer the link again.
        console.warn("following the job:", error);
        showLinks(true);
        wait = Math.min(wait * 2, MOST_MS);
        setTimeout(tick, wait);
      });
  }

  if (boxes().length === 0 || !window.fetch || !window.DOMParser) { return; }
  showLinks(false);
  setTimeout(tick, EVERY_MS);
})();
