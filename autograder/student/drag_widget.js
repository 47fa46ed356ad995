// The browser half of the kit's drag widgets (the arcball and the camera viewer).
//
// A picture rendered in Python is shown in an <img>; pointer presses, moves and releases over it
// are sent to Python as pixel coordinates relative to the picture (x right, y down, origin
// top-left). Python answers with a new picture and the new state, also written out as text in
// <pre class="rotkit-state"> and as JSON in the root's data-state attribute, for tests to read.
//
// Flow control: while Python has not answered the last position (rendered_seq < seq), further
// moves are not sent; only the latest one is kept and sent when the answer comes. A release is
// always sent at once, so the final position is never lost.

function render({ model, el }) {
  const root = document.createElement("div");
  root.className = `rotkit-widget rotkit-${model.get("kind")}`;
  const caption = document.createElement("div");
  caption.className = "rotkit-caption";
  const image = document.createElement("img");
  image.className = "rotkit-image";
  image.draggable = false;
  const state = document.createElement("pre");
  state.className = "rotkit-state";
  const error = document.createElement("pre");
  error.className = "rotkit-error";
  root.append(caption, image, state, error);
  el.appendChild(root);

  let dragging = false;
  let latest = null;
  let sent = model.get("seq");

  function resize() {
    const width = model.get("width");
    const height = model.get("height");
    image.width = width;
    image.height = height;
    image.style.width = `${width}px`;
    image.style.height = `${height}px`;
  }

  function show() {
    const picture = model.get("image");
    if (picture && image.getAttribute("src") !== picture) image.setAttribute("src", picture);
    image.alt = model.get("caption");
    caption.textContent = model.get("caption");
    state.textContent = model.get("state_text");
    const message = model.get("error");
    error.textContent = message;
    error.style.display = message ? "" : "none";
    root.dataset.state = JSON.stringify(model.get("state"));
    root.dataset.rendered = String(model.get("rendered_seq"));
  }

  function pixel(event) {
    const box = image.getBoundingClientRect();
    return [
      ((event.clientX - box.left) * model.get("width")) / box.width,
      ((event.clientY - box.top) * model.get("height")) / box.height,
    ];
  }

  function send(values) {
    sent = Math.max(sent, model.get("seq")) + 1;
    model.set({ ...values, seq: sent });
    model.save_changes();
  }

  function busy() {
    return model.get("rendered_seq") < sent;
  }

  function onDown(event) {
    if (event.button !== 0) return;
    event.preventDefault();
    event.stopPropagation();
    image.setPointerCapture(event.pointerId);
    dragging = true;
    latest = null;
    const where = pixel(event);
    send({ drag_start: where, drag_current: where, dragging: true });
  }

  function onMove(event) {
    if (!dragging) return;
    event.preventDefault();
    latest = pixel(event);
    if (!busy()) {
      const where = latest;
      latest = null;
      send({ drag_current: where });
    }
  }

  function onUp(event) {
    if (!dragging) return;
    event.preventDefault();
    dragging = false;
    latest = null;
    send({ drag_current: pixel(event), dragging: false });
  }

  function onAnswer() {
    if (dragging && latest && !busy()) {
      const where = latest;
      latest = null;
      send({ drag_current: where });
    }
    show();
  }

  // JupyterLab starts a cell drag on mousedown; the picture keeps its presses to itself.
  const swallow = (event) => event.stopPropagation();
  image.addEventListener("pointerdown", onDown);
  image.addEventListener("pointermove", onMove);
  image.addEventListener("pointerup", onUp);
  image.addEventListener("pointercancel", onUp);
  image.addEventListener("mousedown", swallow);
  model.on("change:rendered_seq", onAnswer);
  model.on("change:image", show);
  model.on("change:state_text", show);
  model.on("change:error", show);
  model.on("change:caption", show);
  model.on("change:width", resize);
  model.on("change:height", resize);
  resize();
  show();

  return () => {
    image.removeEventListener("pointerdown", onDown);
    image.removeEventListener("pointermove", onMove);
    image.removeEventListener("pointerup", onUp);
    image.removeEventListener("pointercancel", onUp);
    image.removeEventListener("mousedown", swallow);
    model.off("change:rendered_seq", onAnswer);
    model.off("change:image", show);
    model.off("change:state_text", show);
    model.off("change:error", show);
    model.off("change:caption", show);
    model.off("change:width", resize);
    model.off("change:height", resize);
  };
}

export default { render };
