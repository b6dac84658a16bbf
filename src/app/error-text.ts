/** What a caught value says, for a message: an Error's message, anything else as a string (a rejection may carry any value). */
export function errorText(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
