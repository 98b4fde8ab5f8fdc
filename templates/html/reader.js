// The book reader. Page view: arrow keys and swipes turn the pages (mirrored for right-to-left
// books). Guided view (?view=guided, the "Panel by panel" button): one panel at a time, fitted
// to the screen; arrow keys, space, a swipe, a tap on either side or the Previous and Next
// buttons move panel by panel across pages, and #ID opens at that panel. A panel whose
// lettering would be too small on the screen is shown larger, a screenful at a time. A screen
// too narrow for the page's lettering (a phone) opens in the guided view, unless the reader
// chose the whole page (?view=page, or the switch, remembered). A link from another level of
// detail (?tick=T) lands on the page, and in the guided view on the panel, that shows that
// moment here; either view keeps the reader's place when switching to the other or to another
// level.
(function () {
  'use strict';
  var body = document.body;
  var rtl = body.getAttribute('data-direction') === 'rtl';
  var params = new URLSearchParams(window.location.search);
  var asked = params.get('view');  // guided, page, or none
  var chosen = null;  // the view the reader last switched to, on any page
  try {
    chosen = window.localStorage.getItem('gamecomic-view');
  } catch (error) {
    chosen = null;  // storage refused (private browsing): nothing remembered
  }
  var guided = asked === 'guided' || (!asked && chosen === 'guided');
  var here = window.location.pathname.split('/').pop();

  var wanted = params.has('tick') ? parseInt(params.get('tick'), 10) : NaN;
  if (!isNaN(wanted)) {
    // The last page that begins at or before the moment asked for.
    var entries = (body.getAttribute('data-page-ticks') || '').split(' ').filter(Boolean);
    var target = entries.length ? entries[0].split(':')[1] : null;
    for (var i = 0; i < entries.length; i++) {
      var pair = entries[i].split(':');
      if (parseInt(pair[0], 10) <= wanted) target = pair[1];
    }
    if (target && target !== here) {
      window.location.replace(target + (guided ? '?view=guided&tick=' + wanted : ''));
      return;
    }
  }

  var figure = document.querySelector('figure.page');
  var header = document.querySelector('.bar');
  var panels = figure ? [].slice.call(figure.querySelectorAll('.panel')) : [];
  var viewSwitch = document.querySelector('.view-switch');
  var current = 0;

  function go(url) { window.location.href = url; }

  function tickOf(panel) {
    var tick = parseInt(panel.getAttribute('data-tick'), 10);
    return isNaN(tick) ? null : tick;
  }

  // The level links and the view switch follow the panel being read.
  function keepPlace() {
    var panel = panels[current];
    if (!panel) return;
    var tick = tickOf(panel);
    [].forEach.call(document.querySelectorAll('.levels a:not([aria-current])'), function (link) {
      var parts = link.getAttribute('href').split('?');
      var query = new URLSearchParams(parts[1] || '');
      if (tick !== null) query.set('tick', tick);
      if (guided) query.set('view', 'guided');
      else query.delete('view');
      link.setAttribute('href', parts[0] + '?' + query.toString());
    });
    if (viewSwitch) {
      viewSwitch.setAttribute('href', here + (guided ? '?view=page' : '?view=guided') + '#' + panel.id);
    }
  }

  // The guided view shows a line of lettering at least this high, in CSS px: a panel whose
  // smallest line would be smaller fitted to the screen is shown larger, and the screen moves
  // over it in steps, in reading order.
  var readable = 16.5;
  var scale = 1, sub = 0, steps = 1;

  // The smallest line of lettering in each panel, as a share of the page's width (a share,
  // so the page's transform does not change it).
  function measureLines() {
    var page = figure.getBoundingClientRect();
    panels.forEach(function (panel) { panel.smallestLine = Infinity; });
    [].forEach.call(figure.querySelectorAll('.lettering text'), function (line) {
      var box = line.getBoundingClientRect();
      var x = (box.left + box.width / 2 - page.left) / page.width * 100;
      var y = (box.top + box.height / 2 - page.top) / page.height * 100;
      panels.forEach(function (panel) {
        var left = parseFloat(panel.style.left), top = parseFloat(panel.style.top);
        if (x >= left && x <= left + parseFloat(panel.style.width) && y >= top &&
            y <= top + parseFloat(panel.style.height)) {
          panel.smallestLine = Math.min(panel.smallestLine, box.height / page.width);
        }
      });
    });
  }

  function fit() {
    var panel = panels[current];
    if (!panel) return;
    var left = parseFloat(panel.style.left), top = parseFloat(panel.style.top);
    var width = parseFloat(panel.style.width), height = parseFloat(panel.style.height);
    var pageWidth = figure.offsetWidth, pageHeight = figure.offsetHeight;
    var above = header ? header.offsetHeight : 0;
    var roomWidth = window.innerWidth * 0.96, roomHeight = (window.innerHeight - above) * 0.96;
    var panelWidth = pageWidth * width / 100, panelHeight = pageHeight * height / 100;
    var fitted = Math.min(roomWidth / panelWidth, roomHeight / panelHeight);
    var line = panel.smallestLine * pageWidth;
    scale = isFinite(line) && line * fitted < readable ? Math.min(readable / line, 3 * fitted)
                                                       : fitted;
    // Screens across and down the panel at this size; the steps go along the rows of them.
    var across = Math.max(1, Math.ceil(panelWidth * scale / roomWidth - 0.02));
    var down = Math.max(1, Math.ceil(panelHeight * scale / roomHeight - 0.02));
    steps = across * down;
    if (sub < 0 || sub >= steps) sub = sub < 0 ? steps - 1 : 0;
    var column = sub % across, row = Math.floor(sub / across);
    if (rtl) column = across - 1 - column;
    var spanX = Math.max(0, panelWidth - roomWidth / scale);
    var spanY = Math.max(0, panelHeight - roomHeight / scale);
    var centreX = pageWidth * left / 100 + panelWidth / 2 +
                  (across > 1 ? spanX * (column / (across - 1) - 0.5) : 0);
    var centreY = pageHeight * top / 100 + panelHeight / 2 +
                  (down > 1 ? spanY * (row / (down - 1) - 0.5) : 0);
    var x = window.innerWidth / 2 - centreX * scale;
    var y = above + (window.innerHeight - above) / 2 - centreY * scale;
    figure.style.transform = 'translate(' + x + 'px, ' + y + 'px) scale(' + scale + ')';
    figure.style.clipPath = 'inset(' + top + '% ' + (100 - left - width) + '% ' +
                            (100 - top - height) + '% ' + left + '%)';
  }

  function show(index, last) {
    current = index;
    sub = last ? -1 : 0;
    fit();
    history.replaceState(null, '', '?view=guided#' + panels[current].id);
    keepPlace();
  }

  function step(forward) {
    if (forward && sub + 1 < steps) {
      sub++;
      fit();
    } else if (!forward && sub > 0) {
      sub--;
      fit();
    } else if (forward) {
      if (current + 1 < panels.length) show(current + 1, false);
      else if (body.getAttribute('data-next')) go(body.getAttribute('data-next') + '?view=guided');
    } else if (current > 0) {
      show(current - 1, true);
    } else if (body.getAttribute('data-prev')) {
      go(body.getAttribute('data-prev') + '?view=guided#last');
    }
  }

  // Where the reader starts: the panel the address names, the last panel, the moment asked for.
  var hash = window.location.hash.slice(1);
  try {
    hash = decodeURIComponent(hash);
  } catch (error) {
    // A malformed address (#%): no panel is named, the reader opens at the first.
  }
  for (var k = 0; k < panels.length; k++) {
    if (panels[k].id === hash) current = k;
    var tick = tickOf(panels[k]);
    if (!isNaN(wanted) && tick !== null && tick <= wanted && !hash) current = k;
  }
  if (hash === 'last') current = Math.max(0, panels.length - 1);

  // A screen on which the page, at its width, would show its smallest line of lettering under
  // the readable height opens panel by panel.
  if (!guided && !asked && chosen !== 'page' && panels.length) {
    measureLines();
    var smallest = Math.min.apply(null, panels.map(function (panel) { return panel.smallestLine; }));
    if (isFinite(smallest) && smallest * window.innerWidth < readable) guided = true;
  }

  if (viewSwitch) {
    viewSwitch.hidden = false;
    viewSwitch.textContent = guided ? 'Whole page' : 'Panel by panel';
    viewSwitch.addEventListener('click', function () {
      try {
        window.localStorage.setItem('gamecomic-view', guided ? 'page' : 'guided');
      } catch (error) {
        // Not remembered; the address still says the view.
      }
    });
  }
  var startX = null;
  function swiped(event) {
    if (startX === null) return 0;
    var moved = event.changedTouches[0].clientX - startX;
    startX = null;
    return Math.abs(moved) > 40 ? moved : 0;
  }
  if (figure) {
    figure.addEventListener('touchstart', function (event) {
      startX = event.changedTouches[0].clientX;
    }, { passive: true });
  }
  if (guided && panels.length) {
    body.classList.add('guided');
    // The panel is enlarged: its finest picture, whatever the screen's pixel ratio.
    panels.forEach(function (panel) {
      var finest = (panel.getAttribute('srcset') || '').split(',').pop().trim().split(' ')[0];
      if (!finest) return;
      panel.removeAttribute('srcset');
      panel.src = finest;
    });
    measureLines();
    show(current, hash === 'last');
    window.addEventListener('resize', fit);
    // The lines' heights are the lettering font's: measured again once it is loaded.
    if (document.fonts) {
      document.fonts.ready.then(function () {
        measureLines();
        fit();
      });
    }
    figure.addEventListener('touchend', function (event) {
      var moved = swiped(event);
      if (moved) step(rtl ? moved > 0 : moved < 0);
    });
    document.addEventListener('click', function (event) {
      if (event.target.closest('a, button, .bar')) return;
      var onRight = event.clientX > window.innerWidth / 2;
      step(rtl ? !onRight : onRight);
    });
    var guide = document.querySelector('.guide');
    if (guide) {
      guide.hidden = false;
      guide.querySelector('.guide-back').addEventListener('click', function () { step(false); });
      guide.querySelector('.guide-on').addEventListener('click', function () { step(true); });
    }
  } else {
    keepPlace();
    if (figure) {
      figure.addEventListener('touchend', function (event) {
        var moved = swiped(event);
        var target = body.getAttribute((rtl ? moved > 0 : moved < 0) ? 'data-next' : 'data-prev');
        if (moved && target) go(target);
      });
    }
  }

  document.addEventListener('keydown', function (event) {
    if (event.altKey || event.ctrlKey || event.metaKey || event.shiftKey) return;
    var forward = rtl ? 'ArrowLeft' : 'ArrowRight';
    var backward = rtl ? 'ArrowRight' : 'ArrowLeft';
    if (guided) {
      if (event.key === forward || event.key === ' ' || event.key === 'PageDown') step(true);
      else if (event.key === backward || event.key === 'PageUp') step(false);
      else if (event.key === 'Escape') go(here + '?view=page#' + panels[current].id);
      else return;
      event.preventDefault();
      return;
    }
    var target = '';
    if (event.key === forward || event.key === 'PageDown') target = body.getAttribute('data-next');
    else if (event.key === backward || event.key === 'PageUp') target = body.getAttribute('data-prev');
    else if (event.key === 'Home') target = body.getAttribute('data-first');
    else if (event.key === 'End') target = body.getAttribute('data-last');
    if (target) {
      event.preventDefault();
      go(target);
    }
  });
})();
