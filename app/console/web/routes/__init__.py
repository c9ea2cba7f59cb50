"""The routers the console's app includes, one module per audience: the operator's REST
routes (operator.py) and WebSocket (operator_socket.py), the coordinator's routes
(coordinator.py), the participant's questionnaire page (questionnaire.py), the two pages'
HTML (page.py) and the viser proxy (viser_proxy.py).

Each route turns a request into one call of the room that owns the work (the desk, the
coordinator, the questionnaires) and that room's errors into the statuses it declares
(app.console.web.models). The routers may import the rest of the browser edge (the
rights, the limits, the answers' models, the context they share) and every room below
it. No router imports another, and only the app's assembly (app.console.web.api)
imports them, so each can be read, and left out of an app, on its own."""
