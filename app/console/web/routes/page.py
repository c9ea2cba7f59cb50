"""The console's two pages (the operator's and the coordinator's) and the first visit
with ``?token=``.

The pages themselves hold no session data (they fetch it), so they are served to
anyone the ``Host`` rule lets in: a page opened from another site's link, whose
SameSite=Strict cookie the browser holds back on that navigation, still loads, and its
own requests then carry the cookie. A visit with ``?token=`` trades the token for the
session cookie (:mod:`app.console.web.auth`) and is sent on (303) to the same address
without it, so the token leaves the address bar, the history and whatever is shared
from them. A token that is not one of this console's is answered 401, and nothing
from the request is written into any page.
"""

from __future__ import annotations

import json
from pathlib import Path
from urllib.parse import urlencode

import viser
from fastapi import APIRouter, Request
from fastapi.responses import FileResponse, HTMLResponse, RedirectResponse, Response

from app.console.settings import STEP_RATE
from app.console.web import keymap
from app.console.web.auth import COOKIE, QUERY, Right
from app.console.web.context import ConsoleContext
from app.tools.resources import static_dir

STATIC = static_dir()
_VISER_INDEX = Path(viser.__file__).parent / "client" / "build" / "index.html"
VISER_PATH = "/viser"
BAD_TOKEN = ("<!doctype html><title>askhelp console</title><p>This link's token is not this console's. Open the "
             "link printed where the console was started.</p>")


def pages_router(ctx: ConsoleContext, with_coordinator: bool) -> APIRouter:
    r = APIRouter(include_in_schema=False)

    @r.get("/", response_class=HTMLResponse)
    def operator_page(request: Request) -> Response:
        return trade_token(ctx, request) or HTMLResponse(console_page())

    if with_coordinator:
        @r.get("/coordinator")
        def coordinator_page(request: Request) -> Response:
            return trade_token(ctx, request) or FileResponse(STATIC / "coordinator.html")

    return r


def trade_token(ctx: ConsoleContext, request: Request) -> Response | None:
    """A page request with ``?token=``: the session cookie of the token's right and a 303
    to the same page without it (on loopback with no token, only the 303); 401 for a
    token that is not this console's. None when the request names no token."""
    given = request.query_params.get(QUERY)
    if given is None:
        return None
    right = ctx.secrets.right_of_token(given)
    if right is Right.NONE:
        return HTMLResponse(BAD_TOKEN, status_code=401)
    rest = urlencode([(k, v) for k, v in request.query_params.multi_items() if k != QUERY])
    response = RedirectResponse(request.url.path + (f"?{rest}" if rest else ""), status_code=303)
    if ctx.secrets.needed:
        response.set_cookie(COOKIE, ctx.secrets.cookie_for(right), httponly=True, samesite="strict", path="/",
                            secure=request.url.scheme == "https")
    response.headers["cache-control"] = "no-store"
    response.headers["referrer-policy"] = "no-referrer"
    return response


def console_page() -> str:
    """viser's own client page with askhelp's input and control script added. Nothing
    from the request is written into it. The inline script points the viser client at
    the console's own ``/viser`` (``wss://`` when the page came over HTTPS, as behind a
    reverse proxy), writing ``?websocket=`` into the page's address before viser's
    bundle reads it (no reload), with the page's ``?operator=`` so viser shows that
    operator's robot. The step-rate bounds and the key map come from the
    server too, so the page cannot disagree with the API or with the side panel's key
    table."""
    page = _VISER_INDEX.read_text(encoding="utf-8")
    cfg = json.dumps({"viserPath": VISER_PATH, "stepRate": STEP_RATE.for_page(),
                      "keymap": keymap.for_page()}).replace("<", "\\u003c")
    point = ("(function(){var a=window.ASKHELP,l=window.location,p=new URLSearchParams(l.search);"
             "a.viserUrl=(l.protocol==='https:'?'wss://':'ws://')+l.host+a.viserPath"
             "+(p.get('operator')?'?operator='+encodeURIComponent(p.get('operator')):'');"
             "if(p.get('websocket')!==a.viserUrl){p.set('websocket',a.viserUrl);"
             "history.replaceState(history.state,'',l.pathname+'?'+p.toString()+l.hash);}})();")
    inject = (f'<link rel="stylesheet" href="/static/console.css">'
              f'<script>window.ASKHELP = {cfg};{point}</script><script src="/static/console.js" defer></script>'
              f'<script src="/static/questionnaire.js" defer></script>')
    # The tab's own name (viser's page calls itself "Viser"); the help-request aid changes it.
    page = page.replace("<title>Viser</title>", "<title>askhelp console</title>", 1)
    return page.replace("</head>", inject + "</head>", 1)
