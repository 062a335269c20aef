// The plan form's absent-worker filter: typing part of a name or an ID hides the other
// workers (and the groups left empty). Without JavaScript the whole list is shown.
(function () {
  "use strict";
  var input = document.getElementById("absent-filter");
  var groups = document.getElementById("absent-groups");
  if (!input || !groups) { return; }
  var none = document.getElementById("absent-none");
  input.parentElement.hidden = false;
  function filter() {
    var words = input.value.trim().toLowerCase().split(/\s+/).filter(Boolean);
    var shown = 0;
    groups.querySelectorAll(".absent-group").forEach(function (group) {
      var inGroup = 0;
      group.querySelectorAll("li[data-search]").forEach(function (item) {
        var text = item.getAttribute("data-search");
        // A ticked worker stays in sight, so that nobody is marked absent unseen.
        var match = item.querySelector("input:checked") !== null ||
          words.every(function (word) { return text.indexOf(word) !== -1; });
        item.hidden = !match;
        if (match) { inGroup += 1; }
      });
      group.hidden = inGroup === 0;
      shown += inGroup;
    });
    if (none) { none.hidden = shown > 0; }
  }
  input.addEventListener("input", filter);
  filter();
})();
