"""The browser edge: the server and the app's assembly, the routes and the operator's
socket, who may read and who may drive (tokens, cookies, ``Origin`` and ``Host``
checks), request limits, the viser page and its proxy, the page's HTML.

It may import every room below it (the desk, a robot's life, the questionnaires, the
recording, the drawing); nothing below imports it, so a request's path runs one way:
route, desk, robot, recording."""
