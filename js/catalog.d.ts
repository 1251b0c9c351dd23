// The rule files of anygeo's catalog (rules/) and its examples (examples/), by path: what
// compile()'s `files` takes, so that their imports resolve.
export const catalog: Readonly<Record<string, string>>;
