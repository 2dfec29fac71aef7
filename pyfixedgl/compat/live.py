"""Show frames live in a Tk window (the runner uses it with DISPLAY set and no --out).

Keys typed in the window reach the program's keyboard/special callbacks (or pygame
KEYDOWN events); closing the window ends the run.  Frames are paced to 60 per second of
real time; the program still runs on the virtual clock.
"""
import time

from .session import Key

_real_sleep, _real_clock = time.sleep, time.perf_counter
_TK_SPECIAL = {"Left": "LEFT", "Right": "RIGHT", "Up": "UP", "Down": "DOWN", "Prior": "PAGE_UP",
               "Next": "PAGE_DOWN", "Home": "HOME", "End": "END", "Insert": "INSERT",
               **{f"F{i}": f"F{i}" for i in range(1, 13)}}


class TkViewer:
    def __init__(self, title="pyfixedgl"):
        import tkinter
        self.tk = tkinter
        self.root = tkinter.Tk()
        self.root.title(title)
        self.label = tkinter.Label(self.root, borderwidth=0)
        self.label.pack()
        self.root.bind("<Key>", self._key)
        self.root.protocol("WM_DELETE_WINDOW", self._close)
        self.keys, self.closed, self.image, self.last = [], False, None, 0.0

    def _key(self, event):
        if event.keysym in _TK_SPECIAL:
            self.keys.append(Key(special=_TK_SPECIAL[event.keysym]))
        elif event.char:
            self.keys.append(Key(char=event.char.encode("latin-1", "replace")[:1]))

    def _close(self):
        self.closed = True
        self.root.destroy()

    def show(self, pixels):
        """Display an (h, w, 4) uint8 frame; False once the window is closed."""
        if self.closed:
            return False
        h, w = pixels.shape[:2]
        ppm = b"P6 %d %d 255 " % (w, h) + pixels[:, :, :3].tobytes()
        self.image = self.tk.PhotoImage(data=ppm, format="PPM")
        self.label.configure(image=self.image)
        wait = self.last + 1 / 60 - _real_clock()
        if wait > 0:
            _real_sleep(wait)
        self.last = _real_clock()
        self.root.update()
        return not self.closed

    def poll(self, block=False):
        """Keys typed since the last poll; with block, wait for one (or for the close)."""
        while not self.closed:
            self.root.update()
            if self.keys or not block:
                break
            _real_sleep(1 / 60)
        keys, self.keys = self.keys, []
        return keys
