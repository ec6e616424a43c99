"""What the commands share: the last analysis of each document (its model and result), and a
runner that computes in a thread so that the GUI stays live, with progress and cancel."""
import threading
import time

_last = {}  # document name -> (api.Model, result document)


def remember(doc_name, model, result):
    _last[doc_name] = (model, result)


def last(doc_name):
    """(model, result) of the document's last analysis, or None."""
    return _last.get(doc_name)


class Job:
    """fn(progress) run in a thread; progress is a callback for tsep (it returns True to
    cancel; progress(None) only asks whether to stop). Poll `done`, read `result` / `error`,
    call cancel() to stop soon."""

    def __init__(self, fn):
        self.progress = None  # the last tsep.Progress
        self.result = None
        self.error = None
        self.started = time.monotonic()
        self._cancel = False
        self._thread = threading.Thread(target=self._run, args=(fn,), daemon=True)
        self._thread.start()

    def _on_progress(self, p):
        # tsep's callback (p a tsep.Progress), or p None: only whether to stop.
        if p is not None:
            self.progress = p
        return self._cancel

    def _run(self, fn):
        try:
            self.result = fn(self._on_progress)
        except BaseException as e:  # reported by the caller, on the GUI thread
            self.error = e

    def cancel(self):
        self._cancel = True

    @property
    def done(self):
        return not self._thread.is_alive()

    def wait(self):
        self._thread.join()
