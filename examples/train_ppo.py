"""Train your own agent on the askhelp environment: Stable-Baselines3's PPO on
``askhelp/PointNav-v0``, a few thousand steps, then a few evaluation episodes.

The environment is plain Gymnasium: ``gymnasium.make("askhelp/PointNav-v0", split=...)`` works in
a fresh interpreter once askhelp is installed (no import of askhelp first), with the task's
500-step limit. Observations are a dict of the egocentric RGB frame (64x64x3, uint8) and the
GPS+compass goal vector (distance in metres, angle in radians); the four actions are
move_forward, turn_left, turn_right and stop; the reward is Habitat's PointNav reward (progress
towards the goal, a small slack penalty per step, a bonus for stopping within 0.25 m). SB3's
``MultiInputPolicy`` reads that dict as it is: a CNN over the frame, an MLP over the goal.

A few thousand steps teach PPO little of a 500-step task; the point is the loop. The shipped
navigation policy was trained by imitation instead (``askhelp train nav``), see the docs'
"The navigation policy".

    pip install -e '.[examples]' -c constraints.txt
    python examples/train_ppo.py --timesteps 4096 --out runs/ppo-example
"""

from __future__ import annotations

import argparse
from pathlib import Path

import gymnasium as gym
from stable_baselines3 import PPO


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--split", default="train", help="the scene set to train on (never val or test)")
    ap.add_argument("--timesteps", type=int, default=4096, help="environment steps of PPO")
    ap.add_argument("--n-steps", type=int, default=512, help="steps per PPO rollout")
    ap.add_argument("--eval-episodes", type=int, default=2)
    ap.add_argument("--max-steps", type=int, default=None, help="cut episodes shorter than the task's 500 steps")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=Path("runs/ppo-example"))
    args = ap.parse_args()

    kwargs = {"max_episode_steps": args.max_steps} if args.max_steps else {}
    env = gym.make("askhelp/PointNav-v0", split=args.split, **kwargs)
    model = PPO("MultiInputPolicy", env, n_steps=args.n_steps, batch_size=min(64, args.n_steps), n_epochs=2,
                seed=args.seed, device="cpu", verbose=0)
    model.learn(total_timesteps=args.timesteps)
    args.out.mkdir(parents=True, exist_ok=True)
    model.save(args.out / "ppo-pointnav")

    # The trained policy driving, as any Gymnasium loop would run it.
    successes = 0
    for k in range(args.eval_episodes):
        obs, info = env.reset(seed=args.seed + 1000 + k)
        done = False
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, reward, terminated, truncated, info = env.step(int(action))
            done = terminated or truncated
        successes += bool(info["success"])
        print(f"episode {info['episode_id']}: success {info['success']}, {info['steps']} steps, "
              f"{info['distance_to_goal']:.2f} m from the goal")
    env.close()
    print(f"success {successes}/{args.eval_episodes}; model in {args.out / 'ppo-pointnav.zip'}")


if __name__ == "__main__":
    main()
