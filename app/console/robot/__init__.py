"""One robot's life: its loop, its world (in this process, a worker process or a Ray
actor), its help requests, its lifecycle, its success target, its state and view.

It may import the questionnaires, the recording and the drawing; it knows nothing of the
web or of the desk (a desk answers its requests through the ``HelpLine`` it is given)."""
