"""RNN and LSTM (section 4.6.1): customer utterance vectors in, the agent's speech cluster out.

A many-to-one recurrent network over the customer's utterances so far (one
step per customer turn, a silence is a zero vector), 100 recurrent units, a
softmax over the fold's agent speech clusters; trained with cross entropy on
every turn whose agent utterance was clustered.  Where the thesis trained for
a fixed 1,000 epochs with Adagrad (learning rate 0.001), cuecard trains with
Adam (learning rate 0.001) and stops early on a validation split of the
training interactions (10%, patience 10 epochs), keeping the best weights:
on 173 interactions a fixed epoch count either under- or over-fits.  The
input drops n-grams seen in only one training utterance: on a travel-agent
fold that took the LSTM's fit from 137 s to 51 s (one thread).  torch is
imported here only, when the condition is fitted.

Where the padded inputs of all training interactions would pass
``DENSE_LIMIT`` bytes as one dense array (all of STAR: 16 GB), the same
network (the same initial weights) is trained with its input product
computed from sparse utterance vectors and the recurrence stepped here, one
batch at a time: the memory is the batch's, and the input product costs the
utterances' few n-grams, not every feature; Adam's step is PyTorch's fused one.
The two compute the same function and gradients (a test compares them); only
their rounding differs.
"""

from __future__ import annotations

import numpy as np

from cuecard.compiler.progress import advance
from cuecard.runtime.vectorizer import UtteranceVectorizer

from .base import Condition, Responder

HIDDEN = 100
MAX_EPOCHS = 300
PATIENCE = 10
VALIDATION = 0.1
MIN_DF = 2
BATCH = 32
DENSE_LIMIT = 1 << 30  # bytes of padded float32 inputs past which training reads sparse vectors


def _sequences(training):
    """Per training interaction: customer texts and the agent action index that followed (-1: none)."""
    compiled = training.report.state
    agent = compiled.actions["agent"]
    label_of = {(u.interaction, u.turn): int(label) for u, label in zip(compiled.utterances["agent"], agent.labels)}
    out = []
    for i, inter in enumerate(compiled.turns):
        texts, targets = [], []
        for k in range(0, len(inter.turns) - 1, 2):
            texts.append(inter.turns[k].text)
            targets.append(label_of.get((i, k + 1), -1))
        out.append((texts, targets))
    return out, list(agent.ids)


class _Recurrent(Responder):
    def __init__(self, net, vectorizer, ids, information, *, stepped=False):
        self.net, self.vectorizer, self.ids, self.information = net, vectorizer, ids, information
        # trained past the dense limit: answer by the network's own steps from the utterance's few n-grams, since
        # nn.LSTM's CPU kernel reorders all of its input weights on every call (on all of STAR answering stalled)
        self.stepped = stepped
        self.reset()

    def reset(self):
        self.hidden = None

    def respond(self, text, location, gold_topic):
        import torch

        with torch.no_grad():
            if self.stepped:
                logits, self.hidden = self.net.step(*self.vectorizer.vector(text or ""), self.hidden)
                return self.information.of(self.ids[int(logits.argmax())])
            x = torch.from_numpy(_dense(self.vectorizer, [text]))[None]  # (1, 1, features)
            logits, self.hidden = self.net(x, self.hidden)
        return self.information.of(self.ids[int(logits[0, -1].argmax())])


def _dense(vectorizer, texts) -> np.ndarray:
    out = np.zeros((len(texts), vectorizer.n_features), dtype=np.float32)
    for row, text in enumerate(texts):
        if text:
            indices, weights = vectorizer.vector(text)
            out[row, indices] = weights
    return out


class _RecurrentCondition(Condition):
    cell = "RNN"

    def fit(self, training):
        import torch
        from torch import nn

        torch.manual_seed(0)
        sequences, ids = _sequences(training)
        # features seen once in training teach a network nothing and were most of the LSTM's time (min_df)
        vectorizer = UtteranceVectorizer(min_df=MIN_DF).fit([t for texts, _ in sequences for t in texts if t])
        longest = max(len(texts) for texts, _ in sequences)
        y = np.full((len(sequences), longest), -1, dtype=np.int64)
        for n, (_, targets) in enumerate(sequences):
            y[n, : len(targets)] = targets
        y = torch.from_numpy(y)
        if len(sequences) * longest * vectorizer.n_features * 4 <= DENSE_LIMIT:
            x = np.zeros((len(sequences), longest, vectorizer.n_features), dtype=np.float32)
            for n, (texts, _) in enumerate(sequences):
                x[n, : len(texts)] = _dense(vectorizer, texts)
            inputs = _DenseInputs(torch.from_numpy(x))
        else:
            inputs = _SparseInputs(vectorizer, [texts for texts, _ in sequences])
        order = np.random.default_rng(0).permutation(len(sequences))
        n_val = max(1, int(round(VALIDATION * len(sequences))))
        val, train = torch.from_numpy(order[:n_val]), torch.from_numpy(order[n_val:])
        net = _network(getattr(nn, self.cell), vectorizer.n_features, len(ids))
        # past the limit the input weights are tens of thousands of features wide, and Adam's step over them
        # per tensor was most of a batch's time; the dense path keeps the step its recorded figures were measured with
        fused = True if isinstance(inputs, _SparseInputs) else None
        optimiser = torch.optim.Adam(net.parameters(), lr=1e-3, fused=fused)
        loss_fn = nn.CrossEntropyLoss(ignore_index=-1)
        best, best_state, waited = float("inf"), None, 0
        what = f"training the {self.cell} (at most {MAX_EPOCHS} epochs)"
        for epoch in range(MAX_EPOCHS):
            advance(what, epoch, MAX_EPOCHS)
            net.train()
            for batch in train[torch.randperm(len(train))].split(BATCH):
                optimiser.zero_grad()
                logits = inputs.logits(net, batch)
                loss = loss_fn(logits.reshape(-1, len(ids)), y[batch, : logits.shape[1]].reshape(-1))
                loss.backward()
                optimiser.step()
            net.eval()
            with torch.no_grad():
                losses = []
                for batch in val.split(BATCH if isinstance(inputs, _SparseInputs) else len(val)):
                    logits = inputs.logits(net, batch)
                    target = y[batch, : logits.shape[1]].reshape(-1)
                    losses.append((float(loss_fn(logits.reshape(-1, len(ids)), target)), int((target >= 0).sum())))
                judged = sum(n for _, n in losses)
                if len(losses) == 1:
                    val_loss = losses[0][0]
                else:  # the mean over every judged turn, as one batch would give it
                    val_loss = sum(loss * n for loss, n in losses if n) / judged if judged else float("nan")
            if val_loss < best - 1e-4:
                best, best_state, waited = val_loss, {k: v.clone() for k, v in net.state_dict().items()}, 0
            else:
                waited += 1
                if waited >= PATIENCE:
                    break
        advance(what, MAX_EPOCHS, MAX_EPOCHS)  # early stopping ends the bar too
        if best_state is not None:
            net.load_state_dict(best_state)
        net.eval()
        return _Recurrent(net, vectorizer, ids, training.information, stepped=isinstance(inputs, _SparseInputs))


class _DenseInputs:
    """All training interactions' padded input vectors, one dense array (what fits in ``DENSE_LIMIT``)."""

    def __init__(self, x):
        self.x = x

    def logits(self, net, batch):
        logits, _ = net(self.x[batch])
        return logits


class _SparseInputs:
    """Each interaction's input vectors as sparse rows; a batch's input product is computed from them."""

    def __init__(self, vectorizer, texts_per_interaction):
        self.rows = []  # per interaction: (step, feature, weight) arrays of its nonzero inputs, and its length
        for texts in texts_per_interaction:
            steps, features, weights = [], [], []
            for step, text in enumerate(texts):
                if text:
                    indices, values = vectorizer.vector(text)
                    steps.append(np.full(len(indices), step))
                    features.append(np.asarray(indices))
                    weights.append(np.asarray(values, dtype=np.float32))
            if steps:
                self.rows.append((np.concatenate(steps), np.concatenate(features), np.concatenate(weights), len(texts)))
            else:
                self.rows.append((np.zeros(0, int), np.zeros(0, int), np.zeros(0, np.float32), len(texts)))
        self.n_features = vectorizer.n_features

    def logits(self, net, batch):
        import torch

        parts = [self.rows[int(i)] for i in batch]
        longest = max(length for *_, length in parts)
        rows = np.concatenate([n * longest + steps for n, (steps, *_) in enumerate(parts)])
        features = np.concatenate([features for _, features, _, _ in parts])
        weights = np.concatenate([weights for _, _, weights, _ in parts])
        inputs = (torch.from_numpy(rows.astype(np.int64)), torch.from_numpy(features.astype(np.int64)))
        return net.from_sparse(*inputs, torch.from_numpy(weights), len(parts), longest)


def _sparse_product():
    """(rows, features, weights, n_rows, W) -> the product of the sparse inputs with W's transpose.

    torch.sparse.mm's backward builds W's gradient in the transposed layout and
    copies it back, the largest part of a step on all of STAR's tens of
    thousands of features.  Scattered along W's own rows, the gradient needs no
    copy.
    """
    import torch

    class SparseProduct(torch.autograd.Function):
        @staticmethod
        def forward(ctx, rows, features, weights, n_rows, weight):
            ctx.save_for_backward(rows, features, weights)
            ctx.weight_shape = weight.shape
            out = weight.new_zeros(n_rows, weight.shape[0])
            return out.index_add_(0, rows, weight.t()[features] * weights[:, None])

        @staticmethod
        def backward(ctx, grad):
            rows, features, weights = ctx.saved_tensors
            weight_grad = grad.new_zeros(ctx.weight_shape)
            weight_grad.index_add_(1, features, (grad[rows] * weights[:, None]).t())
            return None, None, None, None, weight_grad

    return SparseProduct.apply


def _network(cell, n_in: int, n_out: int):
    """The recurrent layer and a linear read-out (the softmax is in the loss)."""
    from torch import nn

    sparse_product = _sparse_product()

    class Network(nn.Module):
        def __init__(self):
            super().__init__()
            self.recurrent = cell(n_in, HIDDEN, batch_first=True)
            self.out = nn.Linear(HIDDEN, n_out)

        def forward(self, x, hidden=None):
            states, hidden = self.recurrent(x, hidden)
            return self.out(states), hidden

        def from_sparse(self, rows, features, weights, n_sequences: int, steps: int):
            """The logits of ``forward`` from the inputs' nonzeros: row (sequence x steps + step), feature, weight."""
            import torch

            product = sparse_product(rows, features, weights, n_sequences * steps, self.recurrent.weight_ih_l0)
            inputs = product.reshape(n_sequences, steps, -1)
            state = None
            states = []
            for step in range(steps):
                h, state = self._cell(inputs[:, step], state)
                states.append(h)
            return self.out(torch.stack(states, dim=1))

        def step(self, features, weights, state):
            """One customer turn of one sequence from its utterance vector: (logits, state), state None at first."""
            import torch

            features = torch.as_tensor(np.asarray(features, dtype=np.int64))
            weights = torch.as_tensor(np.asarray(weights, dtype=np.float32))
            projected = (self.recurrent.weight_ih_l0[:, features] @ weights)[None]
            h, state = self._cell(projected, state)
            return self.out(h)[0], state

        def _cell(self, projected, state):
            """PyTorch's equations, its gate order (input, forget, cell, output), from the input product."""
            import torch

            layer = self.recurrent
            gates = projected + layer.bias_ih_l0 + layer.bias_hh_l0
            if state is not None:
                gates = gates + state[0] @ layer.weight_hh_l0.t()
            if isinstance(layer, nn.LSTM):
                i, f, g, o = gates.chunk(4, dim=1)
                c = torch.sigmoid(i) * torch.tanh(g)
                if state is not None:
                    c = c + torch.sigmoid(f) * state[1]
                h = torch.sigmoid(o) * torch.tanh(c)
                return h, (h, c)
            h = torch.tanh(gates)
            return h, (h, None)

    return Network()


class Rnn(_RecurrentCondition):
    name = "rnn"
    description = "a 100-unit RNN over the customer's utterance vectors, softmax over agent speech clusters"
    cell = "RNN"


class Lstm(_RecurrentCondition):
    name = "lstm"
    description = "the same with an LSTM layer"
    cell = "LSTM"
