"""The optimiser of a Gaussian fit: Adam over the Gaussian parameters with per-parameter
learning rates, and 3DGS densification that keeps Adam's state consistent.

Densification (``onboarding.densify``): Gaussians whose accumulated NDC-scaled view-space
gradient is above ``grow_grad2d`` are cloned (small: max scale <= ``grow_scale3d`` x the scene
scale) or split in two (large: sampled inside the parent, scales / 1.6); transparent ones
(opacity < ``prune_opacity``) and, after the first opacity reset, huge ones are pruned. Adam's
moments follow the rows they came from (new rows start at zero). ``reset_opacity`` caps the
opacities at twice the prune threshold and clears their moments.
"""

from __future__ import annotations

import math

import torch

from pipeline.formats.gaussians import Gaussians

PARAM_NAMES = ("means", "quats", "log_scales", "opacity_logits", "sh0", "shN")


class GaussianTrainer:
    """Adam over the Gaussian parameters with densification-aware optimizer state."""

    def __init__(self, g: Gaussians, onb, scene_scale: float, device: str):
        self.onb, self.scene_scale, self.device = onb, scene_scale, device
        t = {"means": g.means, "quats": g.quats, "log_scales": g.log_scales,
             "opacity_logits": g.opacity_logits, "sh0": g.sh[:, :1], "shN": g.sh[:, 1:]}
        self.params = {k: torch.nn.Parameter(v.detach().clone().to(device)) for k, v in t.items()}
        lr = onb.lr
        self.base_lr = {"means": lr.means * scene_scale, "quats": lr.quats,
                        "log_scales": lr.scales, "opacity_logits": lr.opacities,
                        "sh0": lr.sh0, "shN": lr.shN}
        self.opt = torch.optim.Adam([{"params": [self.params[k]], "lr": self.base_lr[k],
                                      "name": k} for k in PARAM_NAMES], eps=1e-15)
        self.reset_stats()

    def gaussians(self) -> Gaussians:
        p = self.params
        return Gaussians(p["means"], p["quats"], p["log_scales"], p["opacity_logits"],
                         torch.cat([p["sh0"], p["shN"]], dim=1))

    @property
    def n(self) -> int:
        return int(self.params["means"].shape[0])

    def reset_stats(self) -> None:
        self.grad2d = torch.zeros(self.n, device=self.device)
        self.count = torch.zeros(self.n, device=self.device)

    def set_means_lr(self, step: int, total: int) -> None:
        frac = step / max(total, 1)
        lr = self.base_lr["means"] * (self.onb.lr.means_final_factor ** frac)
        for group in self.opt.param_groups:
            if group["name"] == "means":
                group["lr"] = lr

    def _remap(self, src: torch.Tensor, new_vals: dict[str, torch.Tensor],
               fresh: torch.Tensor) -> None:
        """Replace every parameter by new_vals (rows from old rows ``src``); Adam moments are
        carried over from ``src`` except for ``fresh`` rows (zeroed)."""
        for group in self.opt.param_groups:
            name = group["name"]
            old = group["params"][0]
            new = torch.nn.Parameter(new_vals[name].detach().contiguous())
            state = self.opt.state.pop(old, None)
            if state:
                for key in ("exp_avg", "exp_avg_sq"):
                    s = state[key][src].clone()
                    s[fresh] = 0
                    state[key] = s
                self.opt.state[new] = state
            group["params"] = [new]
            self.params[name] = new
        self.reset_stats()

    @torch.no_grad()
    def densify(self, step: int) -> dict[str, int]:
        onb, p = self.onb.densify, self.params
        avg = self.grad2d / self.count.clamp_min(1)
        scales_max = p["log_scales"].exp().amax(-1)
        high = avg > onb.grow_grad2d
        small = scales_max <= onb.grow_scale3d * self.scene_scale
        if self.n >= onb.max_gaussians:
            high = torch.zeros_like(high)
        clone, split = high & small, high & ~small
        n_old = self.n
        keep_old = ~split
        idx_keep = torch.nonzero(keep_old)[:, 0]
        idx_clone = torch.nonzero(clone)[:, 0]
        idx_split = torch.nonzero(split)[:, 0]
        vals = {k: [v[idx_keep], v[idx_clone]] for k, v in p.items()}
        if idx_split.numel():
            from pipeline.gaussians.raster_torch import quat_to_rotmat

            rot = quat_to_rotmat(p["quats"][idx_split])
            sc = p["log_scales"][idx_split].exp()
            for _ in range(2):
                noise = torch.randn(idx_split.numel(), 3, device=self.device,
                                    generator=self.gen) * sc
                for k, v in p.items():
                    if k == "means":
                        vals[k].append(v[idx_split] + torch.einsum("nij,nj->ni", rot, noise))
                    elif k == "log_scales":
                        vals[k].append(v[idx_split] - math.log(1.6))
                    else:
                        vals[k].append(v[idx_split])
        src = torch.cat([idx_keep, idx_clone, idx_split, idx_split])
        new_vals = {k: torch.cat(v) for k, v in vals.items()}
        fresh = torch.zeros(src.numel(), dtype=torch.bool, device=self.device)
        fresh[idx_keep.numel() + idx_clone.numel():] = True
        # prune transparent Gaussians, and (after the first reset) huge ones
        op = torch.sigmoid(new_vals["opacity_logits"])
        prune = op < onb.prune_opacity
        if step > self.onb.opacity_reset_every:
            prune |= new_vals["log_scales"].exp().amax(-1) > onb.prune_scale3d * self.scene_scale
        if bool(prune.all()):
            prune[:] = False
        keep = ~prune
        self._remap(src[keep], {k: v[keep] for k, v in new_vals.items()}, fresh[keep])
        return {"clone": int(idx_clone.numel()), "split": int(idx_split.numel()),
                "prune": int(prune.sum()), "n_before": n_old, "n_after": self.n}

    @torch.no_grad()
    def reset_opacity(self) -> None:
        cap = 2 * self.onb.densify.prune_opacity
        logit_cap = math.log(cap / (1 - cap))
        self.params["opacity_logits"].clamp_(max=logit_cap)
        for group in self.opt.param_groups:
            if group["name"] == "opacity_logits":
                st = self.opt.state.get(group["params"][0])
                if st:
                    st["exp_avg"].zero_()
                    st["exp_avg_sq"].zero_()
