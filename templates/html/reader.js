// The book reader: arrow keys turn pages (mirrored for right-to-left books), and a link from
// another level of detail (?tick=T) lands on the page that shows that moment here.
(function () {
  'use strict';
  var body = document.body;
  var rtl = body.getAttribute('data-direction') === 'rtl';

  var params = new URLSearchParams(window.location.search);
  if (params.has('tick')) {
    // The last page that begins at or before the moment asked for.
    var wanted = parseInt(params.get('tick'), 10);
    var entries = (body.getAttribute('data-page-ticks') || '').split(' ').filter(Boolean);
    var target = entries.length ? entries[0].split(':')[1] : null;
    for (var i = 0; i < entries.length; i++) {
      var pair = entries[i].split(':');
      if (parseInt(pair[0], 10) <= wanted) target = pair[1];
    }
    var here = window.location.pathname.split('/').pop();
    if (target && target !== here) {
      window.location.replace(target);
      return;
    }
  }

  document.addEventListener('keydown', function (event) {
    if (event.altKey || event.ctrlKey || event.metaKey || event.shiftKey) return;
    var forward = rtl ? 'ArrowLeft' : 'ArrowRight';
    var backward = rtl ? 'ArrowRight' : 'ArrowLeft';
    var target = '';
    if (event.key === forward || event.key === 'PageDown') target = body.getAttribute('data-next');
    else if (event.key === backward || event.key === 'PageUp') target = body.getAttribute('data-prev');
    else if (event.key === 'Home') target = body.getAttribute('data-first');
    else if (event.key === 'End') target = body.getAttribute('data-last');
    if (target) {
      event.preventDefault();
      window.location.href = target;
    }
  });
})();
