"""A small client for evogait's HTTP API (docs/reference/api.md), standard library only.

    from evogait_client import Client, ApiError
    api = Client("http://127.0.0.1:8080", token="...")   # the token for POST and DELETE, if set
    eid = api.submit_experiment({"name": "demo", "population_size": 8, "generations": 3})
    done = api.wait(eid, on_progress=lambda e: print(e["progress"]))
    best = api.best(eid)               # the best evaluation: genome, indicators, fitness
    script = api.export(best["id"])    # the NAOqi Python script of that gait

Every refusal of the API raises ApiError, carrying the HTTP status and the API's own message
(which names the bad field). A 503 or 429 with Retry-After is retried a few times first.
"""
from __future__ import annotations

import json
import time
import urllib.error
import urllib.parse
import urllib.request
from typing import Any, Callable, Dict, List, Optional, Union

__all__ = ["ApiError", "Client", "TERMINAL_STATES"]

Json = Dict[str, Any]
TERMINAL_STATES = ("completed", "failed", "cancelled")


class ApiError(Exception):
    """The API refused a request: `status` is the HTTP status, `message` the API's own words."""

    def __init__(self, status: int, message: str, method: str, path: str) -> None:
        super().__init__("%s %s: HTTP %d: %s" % (method, path, status, message))
        self.status = status
        self.message = message
        self.method = method
        self.path = path


class Client:
    """One gateway. `url` is its base (http://host:port); the API lives under /api/v1."""

    def __init__(self, url: str, token: Optional[str] = None, timeout_s: float = 60.0, retries: int = 5) -> None:
        self.base = url.rstrip("/") + "/api/v1"
        self.token = token
        self.timeout_s = timeout_s
        self.retries = retries

    # ---- transport
    def _request(self, method: str, path: str, body: Optional[Any] = None,
                 query: Optional[Dict[str, Any]] = None, raw: bool = False) -> Union[Json, str]:
        url = self.base + path
        if query:
            q = {k: v for k, v in query.items() if v is not None}
            if q:
                url += "?" + urllib.parse.urlencode(q)
        data = None if body is None else json.dumps(body).encode("utf-8")
        headers = {"Accept": "application/json"}
        if data is not None:
            headers["Content-Type"] = "application/json"
        if self.token and method in ("POST", "DELETE"):
            headers["Authorization"] = "Bearer " + self.token
        for attempt in range(self.retries + 1):
            req = urllib.request.Request(url, data=data, method=method, headers=headers)
            try:
                with urllib.request.urlopen(req, timeout=self.timeout_s) as res:
                    text = res.read().decode("utf-8")
                    if raw:
                        return text
                    return json.loads(text) if text else {}
            except urllib.error.HTTPError as e:
                text = e.read().decode("utf-8", "replace")
                retry_after = e.headers.get("Retry-After")
                if e.code in (429, 503) and retry_after and attempt < self.retries:
                    time.sleep(min(float(retry_after), 5.0))
                    continue
                try:
                    message = json.loads(text).get("error", text)
                except ValueError:
                    message = text
                raise ApiError(e.code, str(message), method, path) from None
            except urllib.error.URLError as e:
                raise ApiError(0, "cannot reach the gateway: %s" % e.reason, method, path) from None
        raise AssertionError("unreachable")

    def _json(self, method: str, path: str, body: Optional[Any] = None, query: Optional[Dict[str, Any]] = None) -> Json:
        out = self._request(method, path, body, query)
        assert isinstance(out, dict)
        return out

    # ---- experiments
    def submit_experiment(self, config: Json) -> int:
        """Submits an experiment (docs/reference/options.md); returns its id."""
        return int(self._json("POST", "/experiments", config)["id"])

    def experiment(self, experiment_id: int) -> Json:
        return self._json("GET", "/experiments/%d" % experiment_id)

    def experiments(self, status: Optional[str] = None, limit: int = 50, offset: int = 0) -> List[Json]:
        return list(self._json("GET", "/experiments", query={"status": status, "limit": limit, "offset": offset})["experiments"])

    def cancel(self, experiment_id: int) -> Json:
        return self._json("POST", "/experiments/%d/cancel" % experiment_id)

    def resume(self, experiment_id: int) -> Json:
        return self._json("POST", "/experiments/%d/resume" % experiment_id)

    def wait(self, experiment_id: int, poll_s: float = 1.0, timeout_s: Optional[float] = None,
             on_progress: Optional[Callable[[Json], None]] = None) -> Json:
        """Polls until the experiment completes, fails or is cancelled; returns it. Raises
        TimeoutError after timeout_s (None: no limit)."""
        start = time.monotonic()
        while True:
            e = self.experiment(experiment_id)
            if on_progress:
                on_progress(e)
            if e["status"] in TERMINAL_STATES:
                return e
            if timeout_s is not None and time.monotonic() - start > timeout_s:
                raise TimeoutError("experiment %d still %s after %g s" % (experiment_id, e["status"], timeout_s))
            time.sleep(poll_s)

    def best(self, experiment_id: int) -> Json:
        """The experiment's best evaluation."""
        return self._json("GET", "/experiments/%d/best" % experiment_id)

    def pareto(self, experiment_id: int, generation: Optional[int] = None) -> Json:
        """An NSGA-II experiment's front (of a generation, default the last)."""
        return self._json("GET", "/experiments/%d/pareto" % experiment_id, query={"generation": generation})

    def generations(self, experiment_id: int) -> Json:
        return self._json("GET", "/experiments/%d/generations" % experiment_id)

    def evaluations(self, experiment_id: int, **query: Any) -> Json:
        """One page of the experiment's evaluations (the route's query: limit, offset, order_by, ...)."""
        return self._json("GET", "/experiments/%d/evaluations" % experiment_id, query=query)

    # ---- evaluations
    def evaluation(self, evaluation_id: int) -> Json:
        return self._json("GET", "/evaluations/%d" % evaluation_id)

    def evaluate(self, genome: Json, options: Optional[Json] = None) -> Json:
        """One trial of a genome on the farm, now."""
        body: Json = {"genome": genome}
        if options is not None:
            body["options"] = options
        return self._json("POST", "/evaluations", body)

    def trajectory(self, evaluation_id: int) -> Json:
        """The evaluation's trial replayed and recorded: torso poses and joint angles."""
        return self._json("GET", "/evaluations/%d/trajectory" % evaluation_id)

    def export(self, evaluation_id: int, format: str = "naoqi-python", duration_s: Optional[float] = None,
               rate_hz: Optional[float] = None) -> Union[str, Json]:
        """The gait for a real Nao: the NAOqi script (text), or its timeline (json or csv)."""
        out = self._request("GET", "/evaluations/%d/export" % evaluation_id,
                            query={"format": format, "duration_s": duration_s, "rate_hz": rate_hz},
                            raw=format != "json")
        return out

    # ---- the farm
    def workers(self) -> Json:
        return self._json("GET", "/workers")

    def schema(self) -> Json:
        return self._json("GET", "/schema")

    def healthz(self) -> Json:
        return self._json("GET", "/healthz")
