"""The browser edge: the server and the app's assembly, the routers (``routes/``: the
operator's routes and socket, the coordinator's and the questionnaires' routes, the pages'
HTML, the viser proxy), who may read and who may drive (tokens, cookies, ``Origin`` and
``Host`` checks), request limits, the answers' models and the viser page.

It may import every room below it (the desk, a robot's life, the questionnaires, the
recording, the drawing); nothing below imports it, so a request's path runs one way:
route, desk, robot, recording."""
