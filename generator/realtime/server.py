"""The dashboard: one page and a WebSocket, served by aiohttp.

``GET /`` is the page, ``GET /static/NAME`` its script and style (package
data, nothing fetched from elsewhere), ``GET /api/config`` the run's
description (joints, controls, ranges, timing), and ``GET /ws`` the
WebSocket: the session's reports go out as JSON records, the page's
commands come in as JSON messages, each validated by
:func:`generator.realtime.controls.runner_command` before it reaches the
runner (a refused one is answered by an ``error`` record, never applied).

Access: on localhost (the default) the Host header must name the loopback
address (no DNS rebinding); with another ``--host`` every request and the
WebSocket must carry the start-up token (``?token=...``).
"""

from __future__ import annotations

import asyncio
import hmac
import json
from importlib import resources
from typing import Any

from aiohttp import WSMsgType, web

from .controls import (MAX_GOAL, MAX_MOTION, MAX_PULSE_DURATION, MAX_PULSE_TORQUE, ControlError, control_table,
                       runner_command)
from .session import RealtimeError, Session

#: The page's files (package data).
STATIC = {"dashboard.js": "text/javascript", "dashboard.css": "text/css"}
LOOPBACK = ("127.0.0.1", "localhost", "::1", "[::1]")
#: Largest WebSocket message from the page (bytes).
MAX_MESSAGE = 4096


def _static(name: str) -> bytes:
    return resources.files("generator.realtime").joinpath("static", name).read_bytes()


def loopback(host: str) -> bool:
    """Whether ``host`` is a loopback address (no token needed)."""
    return host in LOOPBACK


def make_app(session: Session, token: str | None) -> web.Application:
    """The dashboard's application for one session; ``token`` None: loopback only."""

    @web.middleware
    async def guard(request: web.Request, handler: Any) -> web.StreamResponse:
        if token is not None:
            given = request.query.get("token", "")
            if not hmac.compare_digest(given.encode(), token.encode()):
                raise web.HTTPForbidden(text="robogen rt: a valid ?token= is required\n")
        else:
            host = request.host.rsplit(":", 1)[0] if not request.host.startswith("[") else \
                request.host.split("]")[0] + "]"
            if not loopback(host):
                raise web.HTTPForbidden(text="robogen rt: serves localhost only\n")
        return await handler(request)

    async def index(_: web.Request) -> web.Response:
        return web.Response(body=_static("index.html"), content_type="text/html")

    async def static(request: web.Request) -> web.Response:
        name = request.match_info["name"]
        if name not in STATIC:
            raise web.HTTPNotFound()
        return web.Response(body=_static(name), content_type=STATIC[name])

    def description() -> dict[str, Any]:
        s = session.scenario
        return {"type": "config", "scenario": s.name, "title": s.title, "robot": s.robot.name,
                "controller": s.controller.kind, "nq": session.nq,
                "joints": [j.type for j in s.robot.joints], "duration": s.duration,
                "log_period": s.step * s.solver.log_every, "period": session.ready.get("period"),
                "scheduler": session.ready.get("scheduler"), "saturation": bool(session.ready.get("saturation")),
                "controls": control_table(s), "pulse": {"torque": MAX_PULSE_TORQUE, "duration": MAX_PULSE_DURATION},
                "goal_limits": {"coordinate": MAX_GOAL, "duration": MAX_MOTION},
                "out": str(session.out), "running": session.running, "saved": session.saved is not None,
                "goal": bool(session.ready.get("goal")), "goal_point": [float(v) for v in s.trajectory.goal],
                "goal_duration": s.trajectory.duration}

    async def config(_: web.Request) -> web.Response:
        return web.json_response(description())

    async def socket(request: web.Request) -> web.WebSocketResponse:
        ws = web.WebSocketResponse(max_msg_size=MAX_MESSAGE, heartbeat=20.0)
        await ws.prepare(request)
        outgoing: asyncio.Queue[dict[str, Any]] = asyncio.Queue(maxsize=1000)

        def listener(record: dict[str, Any]) -> None:
            if not outgoing.full():
                outgoing.put_nowait(record)

        async def pump() -> None:
            while True:
                record = await outgoing.get()
                await ws.send_str(json.dumps(record))

        session.listeners.append(listener)
        sender = asyncio.create_task(pump())
        try:
            await ws.send_str(json.dumps(description()))
            if session.last_stat:
                await ws.send_str(json.dumps(session.last_stat))
            async for msg in ws:
                if msg.type != WSMsgType.TEXT:
                    continue
                try:
                    try:
                        message = json.loads(msg.data)
                    except ValueError:
                        raise ControlError("a message must be JSON") from None
                    line = runner_command(message, session.scenario, session.ready)
                    await session.send(line)
                except (ControlError, RealtimeError) as exc:
                    await ws.send_str(json.dumps({"type": "error", "message": str(exc), "refused": True}))
        finally:
            session.listeners.remove(listener)
            sender.cancel()
        return ws

    app = web.Application(middlewares=[guard], client_max_size=MAX_MESSAGE)
    app.router.add_get("/", index)
    app.router.add_get("/static/{name}", static)
    app.router.add_get("/api/config", config)
    app.router.add_get("/ws", socket)
    return app


async def serve(session: Session, host: str, port: int, token: str | None,
                stop: asyncio.Event, announce: Any = print) -> None:
    """Serve the dashboard until ``stop`` is set; the run is ended and recorded then."""
    await session.open()
    runner = web.AppRunner(make_app(session, token), access_log=None)
    await runner.setup()
    site = web.TCPSite(runner, host, port)
    await site.start()
    bound = runner.addresses[0][1] if runner.addresses else port  # --port 0: the one the system chose
    shown = f"[{host}]" if ":" in host else host
    announce(f"rt: {session.scenario.name}: dashboard at http://{shown}:{bound}/"
             + (f"?token={token}" if token else "") + f" (scheduler {session.ready.get('scheduler')}; "
             f"recording to {session.out} at the run's end; Ctrl-C ends)")
    try:
        await stop.wait()
    finally:
        await session.close()
        await runner.cleanup()
