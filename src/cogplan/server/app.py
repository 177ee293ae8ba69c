"""The HTTP and WebSocket API of `cogplan serve` (FastAPI): sessions, commands, their live feeds, the page."""

from __future__ import annotations

import asyncio
import json
from importlib import resources
from typing import Literal

from fastapi import Request, WebSocket
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response
from fastapi_offline import FastAPIOffline
from pydantic import BaseModel, ConfigDict, Field
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.websockets import WebSocketDisconnect

from cogplan.errors import CogplanError
from cogplan.server.guard import ApiLimits, Guard
from cogplan.server.scenes import MAX_SCENE_TOML_BYTES
from cogplan.server.sessions import NoSuchSession, ServerSession, Sessions
from cogplan.server.visibility import is_loopback_client, message_for, result_for

# An error of a request (not of a run: those are in the run's result) and its HTTP status.
_STATUS = {"busy": 409, "not_found": 404, "usage": 400, "unauthorized": 401, "too_large": 413,
           "backend_unavailable": 503, "viewer_unavailable": 503, "memory_unusable": 503, "invalid_request": 422,
           "internal": 500, "host_not_allowed": 421, "origin_not_allowed": 403}


class _Settings(BaseModel):
    """A session's settings; what is left out is the server's default."""

    model_config = ConfigDict(extra="forbid")

    scene: str | None = Field(None, min_length=1, max_length=1000,
                              description="a named scene of the installed domains (kitchen, warehouse…); with the "
                                          "server's --scene-dir, also a .toml file under that folder")
    scene_toml: str | None = Field(None, min_length=1, max_length=MAX_SCENE_TOML_BYTES,
                                   description="a scene file's content, read as that file would be (instead of scene)")
    backend: Literal["symbolic", "pybullet"] | None = None
    planner: str | None = Field(None, min_length=1, max_length=100)
    timeout: float | None = Field(None, gt=0, le=3600, description="planning time limit per call, seconds")
    retries: int | None = Field(None, ge=1, le=20)
    max_replans: int | None = Field(None, ge=0, le=50)
    seed: int | None = None
    nlu: Literal["spacy", "llm", "auto"] | None = None
    choose: Literal["question", "nearest"] | None = Field(
        None, description="an ambiguous reference: a question back (default), or the candidate with the cheapest plan")
    fail: list[str] | None = Field(None, max_length=50, description="symbolic: ACTION[=N] to fail N times")
    inject: list[str] | None = Field(None, max_length=50, description="pybullet: FAULT[=P] to stage")
    sequential: bool | None = Field(None, description="one step at a time, not overlapping steps the plan lets overlap")
    robots: int | None = Field(None, ge=1, le=9, description="robots in the scene, sharing the work")


class _Forget(BaseModel):
    model_config = ConfigDict(extra="forbid")

    what: str = Field("", max_length=200, description="the thing whose habits to forget (\"mugs\"); empty: all")


class _Command(BaseModel):
    model_config = ConfigDict(extra="forbid")

    command: str = Field(min_length=1, max_length=2000, description="what the robot should do, in English")
    wait: bool = Field(False, description="while the session runs another command: wait for it instead of 409")


class _OneShot(_Settings):
    command: str = Field(min_length=1, max_length=2000)
    account: bool = Field(False, description="also give the plain-text account of the run")


def error_response(status: int, kind: str, message: str, **extra) -> JSONResponse:
    return JSONResponse({"error": {"kind": kind, "message": message, **extra}}, status_code=status)


def create_app(sessions: Sessions, limits: ApiLimits = ApiLimits()) -> Guard:
    """The server's ASGI app over `sessions`: the FastAPI app (`.app`) inside the guard of `limits`."""
    from cogplan import __version__

    # FastAPI whose OpenAPI pages (/docs, /redoc) load Swagger UI and ReDoc from the package, not a CDN:
    # they work on a robot's network with no way out.
    app = FastAPIOffline(title="cogplan", version=__version__,
                         description="Tell a robot what to do in plain English, and watch it done: sessions with a "
                                     "world and backend each, commands, their results and a live feed of every tick.")
    app.state.sessions = sessions

    @app.exception_handler(CogplanError)
    async def cogplan_error(request: Request, error: CogplanError):
        return JSONResponse({"error": error.to_json()}, status_code=_STATUS.get(error.kind, 400))

    @app.exception_handler(RequestValidationError)
    async def invalid_request(request: Request, error: RequestValidationError):
        problems = [f"{'.'.join(str(part) for part in problem['loc'])}: {problem['msg']}" for problem in error.errors()]
        fields = [".".join(str(part) for part in problem["loc"][1:]) or "body" for problem in error.errors()]
        return error_response(422, "invalid_request", "; ".join(problems), fields=fields)

    @app.exception_handler(StarletteHTTPException)
    async def http_error(request: Request, error: StarletteHTTPException):
        kind = {404: "not_found", 405: "method_not_allowed"}.get(error.status_code, "http")
        return error_response(error.status_code, kind, str(error.detail))

    # --- the page ---------------------------------------------------------------------------------

    @app.get("/", include_in_schema=False)
    def page() -> Response:
        return _static_file("index.html")

    @app.get("/static/{name}", include_in_schema=False)
    def static(name: str) -> Response:
        return _static_file(name)

    @app.get("/js/{path:path}", include_in_schema=False)
    def viewer(path: str) -> Response:
        from cogplan.server.assets import viewer_asset

        found = viewer_asset("js/" + path)
        if found is None:
            return error_response(404, "not_found", f"no viewer file js/{path}")
        content, media_type = found
        return Response(content, media_type=media_type, headers={"Cache-Control": "max-age=86400"})

    # --- the API ----------------------------------------------------------------------------------

    @app.get("/api/health", tags=["server"])
    def health() -> dict:
        return {"status": "ok", "version": __version__}

    @app.get("/api/sessions", tags=["sessions"])
    def list_sessions() -> list[dict]:
        return [session.describe() for session in sessions.all()]

    @app.post("/api/sessions", status_code=201, tags=["sessions"])
    def open_session(settings: _Settings) -> dict:
        """A new session: its own world (the scene at its start) and backend."""
        return sessions.open(*sessions.requested(settings.model_dump())).describe()

    @app.get("/api/sessions/{session_id}", tags=["sessions"])
    def session_info(session_id: str) -> dict:
        return sessions.get(session_id).describe()

    @app.delete("/api/sessions/{session_id}", status_code=204, tags=["sessions"])
    def close_session(session_id: str) -> Response:
        """Close the session: its running command is stopped and its backend closed."""
        sessions.close(session_id)
        return Response(status_code=204)

    @app.post("/api/sessions/{session_id}/commands", tags=["commands"])
    def run_command(session_id: str, request: _Command, asked: Request) -> dict:
        """Run a command to its end in the session; the result is what `cogplan run --json` prints (a client
        not on the server's machine gets `trace_id` and `record_id` for the paths). 409 while the session runs
        another (unless `wait`)."""
        result = sessions.get(session_id).run(request.command, wait=request.wait).to_json()
        return result_for(result, is_loopback_client(asked.scope))

    @app.post("/api/sessions/{session_id}/plan", tags=["commands"])
    def plan_in_session(session_id: str, request: _Command) -> dict:
        """Understand and plan a command from the session's observed state, without running it."""
        from cogplan.session.presentation import plan_payload

        return plan_payload(sessions.get(session_id).plan(request.command))

    @app.post("/api/sessions/{session_id}/cancel", tags=["commands"])
    def cancel(session_id: str) -> dict:
        """Stop the running command at its next tick; the robot halts where it is."""
        return {"cancelled": sessions.get(session_id).cancel()}

    @app.post("/api/sessions/{session_id}/reset", tags=["sessions"])
    def reset(session_id: str) -> dict:
        """Back to the scene's start: a new backend, nothing mentioned."""
        session = sessions.get(session_id)
        session.reset()
        return session.describe()

    @app.get("/api/sessions/{session_id}/state", tags=["sessions"])
    def state(session_id: str) -> dict:
        """The facts that can change, as the backend observes them now."""
        return {"state": sessions.get(session_id).state()}

    @app.get("/api/sessions/{session_id}/habits", tags=["sessions"])
    def habits(session_id: str) -> dict:
        """The household's habits the session was told ("we keep the mugs in the cabinet")."""
        return {"habits": sessions.get(session_id).habits()}

    @app.post("/api/sessions/{session_id}/forget", tags=["sessions"])
    def forget(session_id: str, request: _Forget) -> dict:
        """Forget the habits about a thing ("mugs"), or all of them when none is named."""
        return {"habits": sessions.get(session_id).forget(request.what)}

    @app.get("/api/sessions/{session_id}/last", tags=["sessions"])
    def last_run(session_id: str, asked: Request) -> dict:
        """The last command: its result, plans and account."""
        showing = sessions.get(session_id).showing
        return {"command": showing.command, "result": result_for(showing.result, is_loopback_client(asked.scope)),
                "plan": showing.plan, "account": showing.account}

    @app.get("/api/sessions/{session_id}/trace", tags=["sessions"])
    def trace(session_id: str, trace_id: str | None = None) -> dict:
        """A command's trace, the events its trace file holds: the session's last, or the one of `trace_id`
        (as a run's result gives it)."""
        trace_id, events = sessions.get(session_id).trace(trace_id)
        return {"trace_id": trace_id, "events": events}

    @app.get("/api/sessions/{session_id}/tree", tags=["sessions"])
    def tree(session_id: str) -> dict:
        """The last command's tree as py_trees_js draws it, with each node's status."""
        session = sessions.get(session_id)
        return {"tree": session.showing.tree, "text": session.session.last_tree}

    @app.get("/api/sessions/{session_id}/camera.jpg", tags=["sessions"])
    def camera(session_id: str) -> Response:
        """The robot's cameras, the latest frame (pybullet sessions)."""
        jpeg = sessions.get(session_id).camera_jpeg()
        if jpeg is None:
            return error_response(404, "not_found", "the symbolic backend has no camera")
        return Response(jpeg, media_type="image/jpeg", headers={"Cache-Control": "no-store"})

    @app.websocket("/api/sessions/{session_id}/stream")
    async def stream(websocket: WebSocket, session_id: str) -> None:
        """The session's live feed: hello, then run_start, event, tree, plan, frame and run_end messages."""
        try:
            session = sessions.get(session_id)
        except NoSuchSession:
            await websocket.close(code=4404, reason="no such session")
            return
        await websocket.accept()
        await _feed(websocket, session, is_loopback_client(websocket.scope))

    @app.post("/api/run", tags=["one-shot"])
    def run_once(request: _OneShot, asked: Request) -> dict:
        """Run one command in a new world and close it, as `cogplan run --json` does."""
        settings = request.model_dump(exclude={"command", "account"})
        session = sessions.open(*sessions.requested(settings))
        try:
            result = session.run(request.command)
            payload = result_for(result.to_json(), is_loopback_client(asked.scope))
            return {"result": payload, "account": result.account()} if request.account else payload
        finally:
            sessions.close(session.id)

    @app.post("/api/plan", tags=["one-shot"])
    def plan_once(request: _OneShot) -> dict:
        """Understand and plan one command from the scene's start, as `cogplan plan --json` does."""
        from cogplan.session import Session
        from cogplan.session.presentation import plan_payload, unfinished_payload

        config, scene = sessions.requested(request.model_dump(exclude={"command", "account", "fail", "inject", "backend",
                                                                       "seed"}))
        try:
            return plan_payload(Session(config, scene).plan(request.command))
        except CogplanError as error:
            if error.kind in ("usage", "backend_unavailable"):
                raise
            return unfinished_payload(request.command, error, order=[])

    return Guard(app, limits)


async def _feed(websocket: WebSocket, session: ServerSession, loopback: bool) -> None:
    queue = session.feed.join(loopback)
    listening = asyncio.ensure_future(_until_closed(websocket))
    try:
        hello = await asyncio.to_thread(session.hello)
        await websocket.send_text(json.dumps(message_for(hello, loopback), default=str))
        while True:
            waiting = asyncio.ensure_future(queue.get())
            done, _ = await asyncio.wait({waiting, listening}, return_when=asyncio.FIRST_COMPLETED)
            if listening in done:
                waiting.cancel()
                return
            text = waiting.result()
            if text is None:  # the server is stopping
                await websocket.close(code=1001, reason="the server is stopping")
                return
            await websocket.send_text(text)
    except (WebSocketDisconnect, RuntimeError, OSError):
        return  # the viewer went away; the run goes on
    finally:
        listening.cancel()
        session.feed.leave(queue)


async def _until_closed(websocket: WebSocket) -> None:
    try:
        while True:
            message = await websocket.receive()
            if message["type"] == "websocket.disconnect":
                return
    except (WebSocketDisconnect, RuntimeError):
        return


def _static_file(name: str) -> Response:
    media = {"html": "text/html; charset=utf-8", "js": "text/javascript; charset=utf-8", "css": "text/css",
             "png": "image/png", "svg": "image/svg+xml"}
    folder = resources.files("cogplan.server") / "static"
    path = folder / name
    if "/" in name or name.startswith(".") or not path.is_file():
        return error_response(404, "not_found", f"no page file {name}")
    return Response(path.read_bytes(), media_type=media.get(name.rsplit(".", 1)[-1], "application/octet-stream"),
                    headers={"Cache-Control": "no-cache"})
