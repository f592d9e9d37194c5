"""A client of `aoplan serve` (docs/SERVICE.md), with the standard library only: ``aoplan.Client``
of the package, and a file that works alone (it imports nothing of aoplan), for a controller
without the compiled module.

    from aoplan import Client
    c = Client("http://127.0.0.1:8080")
    model = c.add_model("examples/satellite.json")      # a path, a dict or JSON text
    repair = c.start_repair(model, faulty=["M"])
    repair = c.done(repair["id"], repair["next"][0])   # the first task that can start now
    repair = c.event(repair["id"], seized=["bolts-M"])

Every call returns the server's JSON answer as Python objects, or raises ServiceError with the
HTTP status and the server's message. One Client keeps one connection open (HTTP keep-alive):
use one per thread.
"""

import http.client
import json
import os
import time
import urllib.parse


class ServiceError(Exception):
    def __init__(self, status, message):
        super().__init__(f"HTTP {status}: {message}")
        self.status = status
        self.message = message


class Client:
    def __init__(self, url="http://127.0.0.1:8080", token=None, timeout=30):
        parts = urllib.parse.urlsplit(url)
        self._host = parts.hostname
        self._port = parts.port or 80
        self._headers = {"Content-Type": "application/json"}
        if token:
            self._headers["Authorization"] = f"Bearer {token}"
        self._timeout = timeout
        self._connection = None
        self._used = 0.0

    def close(self):
        if self._connection:
            self._connection.close()
            self._connection = None

    def request(self, method, path, body=None):
        """The answer to one request as (status, JSON); no exception for 4xx."""
        data = body if body is None or isinstance(body, (bytes, str)) else json.dumps(body)
        if isinstance(data, str):
            data = data.encode()
        # The server closes a connection idle for 2 s: a request after a pause opens a new one,
        # rather than find out by failing (and a POST that failed is not sent again).
        if self._connection is not None and time.monotonic() - self._used > 1.0:
            self.close()
        for attempt in (0, 1):
            if self._connection is None:
                self._connection = http.client.HTTPConnection(self._host, self._port, timeout=self._timeout)
            try:
                self._connection.request(method, path, body=data, headers=self._headers)
                response = self._connection.getresponse()
                text = response.read()
                self._used = time.monotonic()
                break
            except (http.client.RemoteDisconnected, BrokenPipeError, ConnectionResetError):
                # The server closed an idle kept-alive connection: once more on a new one. A
                # request that reached a server that then died is not sent again here.
                self.close()
                if attempt or method != "GET":
                    raise
        return response.status, json.loads(text) if text else None

    def _call(self, method, path, body=None):
        status, doc = self.request(method, path, body)
        if status >= 400:
            raise ServiceError(status, doc.get("error", "") if isinstance(doc, dict) else str(doc))
        return doc

    def health(self):
        return self._call("GET", "/v1/health")

    def add_model(self, model):
        """The model's id. `model`: a path to a model file, a dict, or JSON text."""
        if isinstance(model, dict):
            text = json.dumps(model)
        elif isinstance(model, str) and not model.lstrip().startswith("{") and os.path.exists(model):
            with open(model, encoding="utf-8") as f:
                text = f.read()
        else:
            text = model
        return self._call("POST", "/v1/models", text)["id"]

    def model(self, model_id):
        return self._call("GET", f"/v1/models/{model_id}")

    def remove_model(self, model_id):
        """Refused (HTTP 409) while a repair uses the model."""
        return self._call("DELETE", f"/v1/models/{model_id}")

    def start_repair(self, model_id, faulty, criterion=None, modules=None, resources=None):
        body = {"model": model_id, "faulty": list(faulty) if not isinstance(faulty, str) else [faulty]}
        if criterion is not None:
            body["criterion"] = criterion
        if modules is not None:
            body["modules"] = modules
        if resources is not None:
            body["resources"] = resources
        return self._call("POST", "/v1/repairs", body)

    def repair(self, repair_id):
        return self._call("GET", f"/v1/repairs/{repair_id}")

    def repairs(self):
        return self._call("GET", "/v1/repairs")["repairs"]

    def remove_repair(self, repair_id):
        return self._call("DELETE", f"/v1/repairs/{repair_id}")

    def event(self, repair_id, **event):
        """done=TASK, or failed=TASK, seized=[ids], lost_tools=[tools]."""
        return self._call("POST", f"/v1/repairs/{repair_id}/events", event)

    def done(self, repair_id, task):
        """`task`: an element of the repair's "next" (a task, or the replacements)."""
        return self.event(repair_id, done=task)
